// The one place where yaml-cpp is used.
#include "models/yaml_tree.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

namespace cobuild::models::yaml {
namespace {

// Builds a Tree from yaml-cpp's parser events (no yaml-cpp nodes).
class Builder : public YAML::EventHandler {
 public:
  explicit Builder(Tree& tree) : tree_(tree) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    Attach(Make(Kind::kNull, mark), anchor);
  }
  void OnAlias(const YAML::Mark&, YAML::anchor_t anchor) override {
    auto it = anchors_.find(anchor);
    if (it != anchors_.end()) Attach(it->second, 0);
  }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    Node node = MakeNode(Kind::kScalar, mark);
    node.text = value;
    node.quoted = tag == "!";
    Attach(tree_.Add(std::move(node)), anchor);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    Open(Kind::kSequence, mark, anchor);
  }
  void OnSequenceEnd() override { stack_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    Open(Kind::kMap, mark, anchor);
  }
  void OnMapEnd() override { stack_.pop_back(); }

 private:
  static Node MakeNode(Kind kind, const YAML::Mark& mark) {
    Node node;
    node.kind = kind;
    node.line = mark.line + 1;
    node.column = mark.column + 1;
    return node;
  }
  int Make(Kind kind, const YAML::Mark& mark) { return tree_.Add(MakeNode(kind, mark)); }

  void Open(Kind kind, const YAML::Mark& mark, YAML::anchor_t anchor) {
    const int index = Make(kind, mark);
    Attach(index, anchor);
    stack_.push_back(index);
  }
  void Attach(int index, YAML::anchor_t anchor) {
    if (anchor != 0) anchors_[anchor] = index;
    if (stack_.empty()) {
      if (tree_.root() < 0) tree_.set_root(index);
      return;
    }
    tree_.mutable_node(stack_.back()).items.push_back(index);
  }

  Tree& tree_;
  std::vector<int> stack_;
  std::map<YAML::anchor_t, int> anchors_;
};

// ---- the fast path for one-line flow-style parts ---------------------------

bool PlainChar(char ch) {
  return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
         ch == '_' || ch == '.' || ch == '-' || ch == '+' || ch == '/';
}

// Scans `- {key: value, key: [a, b], ...}` lines; gives up (nullopt) on
// anything else so that yaml-cpp reads the file instead.
class FlowLineScanner {
 public:
  FlowLineScanner(Tree& tree, std::string_view line, int line_number)
      : tree_(tree), s_(line), line_(line_number) {}

  std::optional<int> PartItem() {
    Spaces();
    if (!Take('-') || !Take(' ')) return std::nullopt;
    Spaces();
    const int map = New(Kind::kMap);
    if (!Take('{')) return std::nullopt;
    Spaces();
    if (Peek() != '}') {
      while (true) {
        const auto key = Scalar();
        if (!key || !Take(':') || !Take(' ')) return std::nullopt;
        Spaces();
        std::optional<int> value;
        if (Peek() == '[') value = Sequence();
        else value = Scalar();
        if (!value) return std::nullopt;
        tree_.mutable_node(map).items.push_back(*key);
        tree_.mutable_node(map).items.push_back(*value);
        Spaces();
        if (Take(',')) {
          Spaces();
          continue;
        }
        break;
      }
    }
    if (!Take('}')) return std::nullopt;
    Spaces();
    if (pos_ != s_.size() && s_[pos_] != '#') return std::nullopt;
    return map;
  }

 private:
  char Peek() const { return pos_ < s_.size() ? s_[pos_] : '\0'; }
  bool Take(char ch) {
    if (Peek() != ch) return false;
    ++pos_;
    return true;
  }
  void Spaces() {
    while (Peek() == ' ') ++pos_;
  }
  int New(Kind kind) {
    Node node;
    node.kind = kind;
    node.line = line_;
    node.column = static_cast<int>(pos_) + 1;
    return tree_.Add(std::move(node));
  }
  std::optional<int> Scalar() {
    const std::size_t start = pos_;
    while (PlainChar(Peek())) ++pos_;
    if (pos_ == start) return std::nullopt;
    const std::string_view text = s_.substr(start, pos_ - start);
    if (text.front() == '-' && text.size() > 1 && !(text[1] >= '0' && text[1] <= '9') && text[1] != '.') {
      return std::nullopt;  // '-x' is YAML-legal but unusual: leave it to yaml-cpp
    }
    Node node;
    node.kind = Kind::kScalar;
    node.line = line_;
    node.column = static_cast<int>(start) + 1;
    node.text = text;
    return tree_.Add(std::move(node));
  }
  std::optional<int> Sequence() {
    const int seq = New(Kind::kSequence);
    Take('[');
    Spaces();
    if (Take(']')) return seq;
    while (true) {
      const auto item = Scalar();
      if (!item) return std::nullopt;
      tree_.mutable_node(seq).items.push_back(*item);
      Spaces();
      if (Take(',')) {
        Spaces();
        continue;
      }
      if (Take(']')) return seq;
      return std::nullopt;
    }
  }

  Tree& tree_;
  std::string_view s_;
  int line_;
  std::size_t pos_{0};
};

// Where a document starts; nothing else of it is kept.
class DocumentStart : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override { mark_ = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
  YAML::Mark mark_;
};

struct OpenBracket {
  int line, column;
  char bracket;
};

// The outermost flow collection ('[' or '{') still open at byte `end` of the
// text, skipping quoted scalars and comments; none when every one is closed.
std::optional<OpenBracket> UnclosedFlow(std::string_view text, std::size_t end) {
  std::vector<OpenBracket> open;
  int line = 1, column = 1;
  char quote = 0;
  bool comment = false;
  for (std::size_t i = 0; i < std::min(end, text.size()); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      column = 1;
      comment = false;
      continue;
    }
    if (comment) {
    } else if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t')) {
      comment = true;
    } else if (c == '[' || c == '{') {
      open.push_back({line, column, c});
    } else if ((c == ']' || c == '}') && !open.empty()) {
      open.pop_back();
    }
    ++column;
  }
  if (open.empty()) return std::nullopt;
  return open.front();
}

void ParseWithYamlCpp(std::string_view text, const std::string& file, Tree& tree) {
  try {
    std::istringstream in{std::string(text)};
    YAML::Parser parser(in);
    Builder builder(tree);
    parser.HandleNextDocument(builder);
    // a file is one document: a second one would be silently dropped
    DocumentStart second;
    if (parser.HandleNextDocument(second)) {
      throw InputError({file, second.mark_.line + 1, second.mark_.column + 1},
                       "a second YAML document ('---'): a cobuild file holds one");
    }
  } catch (const YAML::DeepRecursion& e) {
    throw InputError({file, e.mark.line + 1, e.mark.column + 1},
                     "nesting is too deep (more than " + std::to_string(e.depth()) +
                         " levels); cobuild files need only a few");
  } catch (const YAML::Exception& e) {
    SourceLocation where{file, 0, 0};
    if (e.mark.is_null()) throw InputError(where, "malformed YAML: " + e.msg);
    where = {file, e.mark.line + 1, e.mark.column + 1};
    // yaml-cpp notices an unclosed '[' or '{' only lines later, where what
    // follows no longer fits in it: point at the bracket itself
    if (const auto open = UnclosedFlow(text, static_cast<std::size_t>(e.mark.pos))) {
      throw InputError({file, open->line, open->column},
                       std::string("malformed YAML: this '") + open->bracket + "' is never closed (yaml-cpp: " + e.msg +
                           " at " + std::to_string(where.line) + ":" + std::to_string(where.column) + ")");
    }
    throw InputError(where, "malformed YAML: " + e.msg);
  }
}

// The fast path: the text before a top-level `parts:` line goes to yaml-cpp;
// after it, every line must be blank, a comment, or one flow-style part.
std::optional<Tree> TryFastPath(std::string_view text, const std::string& file) {
  std::size_t at = 0;
  int line = 1;
  std::size_t parts_line_start = std::string_view::npos;
  while (at < text.size()) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    const std::string_view l = text.substr(at, end - at);
    if (l == "parts:" || l == "parts:\r") {
      parts_line_start = at;
      break;
    }
    at = end + 1;
    ++line;
  }
  if (parts_line_start == std::string_view::npos) return std::nullopt;
  Tree tree;
  ParseWithYamlCpp(text.substr(0, parts_line_start), file, tree);
  if (tree.root() < 0 || tree.node(tree.root()).kind != Kind::kMap) return std::nullopt;
  // check the shape of every line now (cheap: no nodes kept), so that a file
  // the fast path cannot read goes to yaml-cpp whole
  std::vector<PartLine> lines;
  Tree scratch;
  at = text.find('\n', parts_line_start);
  at = at == std::string_view::npos ? text.size() : at + 1;
  int number = line + 1;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string_view::npos) end = text.size();
    std::string_view l = text.substr(at, end - at);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    const std::size_t first = l.find_first_not_of(' ');
    if (first != std::string_view::npos && l[first] != '#') {
      if (first == 0) return std::nullopt;  // another top-level key: not our shape
      scratch.Clear();
      if (!FlowLineScanner(scratch, l, number).PartItem()) return std::nullopt;
      lines.push_back({number, l});
    }
    at = end + 1;
    ++number;
  }
  if (lines.empty()) return std::nullopt;
  Node key;
  key.kind = Kind::kScalar;
  key.line = line;
  key.column = 1;
  key.text = "parts";
  const int key_index = tree.Add(std::move(key));
  Node seq;
  seq.kind = Kind::kSequence;
  seq.line = lines.front().line;
  seq.column = 3;
  const int seq_index = tree.Add(std::move(seq));
  tree.mutable_node(tree.root()).items.push_back(key_index);
  tree.mutable_node(tree.root()).items.push_back(seq_index);
  tree.Defer(seq_index, std::move(lines));
  return tree;
}

}  // namespace

int ParsePartLine(const PartLine& line, Tree& scratch) {
  scratch.Clear();
  const auto item = FlowLineScanner(scratch, line.text, line.line).PartItem();
  COBUILD_DEMAND(item.has_value());  // Parse checked every line
  return *item;
}

Tree Parse(std::string_view text, const std::string& file) {
  if (auto fast = TryFastPath(text, file)) return std::move(*fast);
  Tree tree;
  ParseWithYamlCpp(text, file, tree);
  if (tree.root() < 0 || tree.node(tree.root()).kind == Kind::kNull) {
    throw InputError({file, 1, 1}, "file is empty; expected a mapping");
  }
  return tree;
}

}  // namespace cobuild::models::yaml
