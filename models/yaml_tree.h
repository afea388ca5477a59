#pragma once
// Internal to the loaders: a parsed YAML document as a compact tree with
// 1-based line and column on every node. yaml-cpp builds it for any YAML; a
// fast scanner builds the `parts:` list when every part is one flow-style line
// of plain scalars (as generators write them), which yaml-cpp reads about ten
// times slower. Both give the same tree for the same text.

#include <string>
#include <string_view>
#include <vector>

#include "models/error.h"

namespace cobuild::models::yaml {

enum class Kind : unsigned char { kNull, kScalar, kSequence, kMap };

struct Node {
  Kind kind{Kind::kNull};
  bool quoted{false};     // a quoted (or explicitly tagged !) scalar is a string
  int line{0}, column{0}; // 1-based
  std::string text;       // scalar value
  std::vector<int> items; // sequence: elements; map: key, value, key, value, ...
};

/// One line of the `parts:` list that the fast scanner will read on demand.
struct PartLine {
  int line{0};
  std::string_view text;  // into the parsed text, which must outlive the tree
};

class Tree {
 public:
  const Node& node(int index) const { return nodes_[index]; }
  int root() const { return root_; }
  std::size_t size() const { return nodes_.size(); }

  void Clear() {
    nodes_.clear();
    root_ = -1;
  }
  int Add(Node node) {
    nodes_.push_back(std::move(node));
    return static_cast<int>(nodes_.size()) - 1;
  }
  Node& mutable_node(int index) { return nodes_[index]; }
  void set_root(int index) { root_ = index; }

  /// The `parts:` sequence node when the fast path deferred its items, else -1.
  int deferred_parts() const { return deferred_parts_; }
  const std::vector<PartLine>& part_lines() const { return part_lines_; }
  void Defer(int sequence, std::vector<PartLine> lines) {
    deferred_parts_ = sequence;
    part_lines_ = std::move(lines);
  }

 private:
  std::vector<Node> nodes_;
  int deferred_parts_{-1};
  std::vector<PartLine> part_lines_;
  int root_{-1};
};

/// Parses `text`; errors are InputErrors in `file` (malformed YAML, too deep
/// nesting, an empty document). When the fast path applies, the items of the
/// top-level `parts:` list are left as lines (Tree::part_lines) for ParsePartLine.
Tree Parse(std::string_view text, const std::string& file);

/// Parses one deferred part line into `scratch` (cleared first) and returns
/// the index of its mapping node.
int ParsePartLine(const PartLine& line, Tree& scratch);

}  // namespace cobuild::models::yaml
