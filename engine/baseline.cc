#include "engine/baseline.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "models/error.h"
#include "models/yaml_tree.h"

namespace cobuild::engine {
namespace {

constexpr double kDefaultTolerance = 0.001;  // m

std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

std::string List(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t k = 0; k < items.size(); ++k) out += (k ? ", " : "") + Quote(items[k]);
  return out + "]";
}

std::string Number(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6f", x);
  return buf;
}

// The placements of each assembly robot, in order.
std::map<std::string, std::vector<std::string>> Orders(const RunReport& r) {
  std::map<std::string, std::vector<std::string>> by_robot;
  for (std::size_t i = 0; i < r.placed_by.size(); ++i) by_robot["a" + std::to_string(i)];
  for (const Placement& p : r.placements) by_robot["a" + std::to_string(p.robot)].push_back(p.part);
  return by_robot;
}

std::vector<std::string> Violations(const RunReport& r) {
  std::vector<std::string> out;
  for (const Violation& v : r.violations) out.push_back(v.kind + (v.part.empty() ? "" : " " + v.part));
  return out;
}

// A parsed baseline: its top-level keys, with where they are.
class Reader {
 public:
  Reader(const std::string& text, const std::string& file) : file_(file), tree_(models::yaml::Parse(text, file)) {
    const models::yaml::Node& root = tree_.node(tree_.root());
    if (root.kind != models::yaml::Kind::kMap) Fail(root, "a baseline is a mapping of keys");
    for (std::size_t k = 0; k + 1 < root.items.size(); k += 2) keys_[tree_.node(root.items[k]).text] = root.items[k + 1];
  }
  [[noreturn]] void Fail(const models::yaml::Node& node, const std::string& message) const {
    throw models::InputError({file_, node.line, node.column}, message);
  }
  void Expect(const std::set<std::string>& allowed) const {
    const models::yaml::Node& root = tree_.node(tree_.root());
    for (std::size_t k = 0; k + 1 < root.items.size(); k += 2) {
      const models::yaml::Node& key = tree_.node(root.items[k]);
      if (!allowed.count(key.text)) Fail(key, "unknown key '" + key.text + "' in a baseline");
    }
  }
  bool Has(const std::string& key) const { return keys_.count(key) > 0; }
  const models::yaml::Node& Get(const std::string& key) const {
    const auto it = keys_.find(key);
    if (it == keys_.end()) Fail(tree_.node(tree_.root()), "a baseline needs '" + key + "'");
    return tree_.node(it->second);
  }
  std::string Scalar(const std::string& key) const {
    const models::yaml::Node& n = Get(key);
    if (n.kind != models::yaml::Kind::kScalar) Fail(n, "'" + key + "' must be a single value");
    return n.text;
  }
  bool Bool(const std::string& key) const {
    const std::string s = Scalar(key);
    if (s != "true" && s != "false") Fail(Get(key), "'" + key + "' must be true or false");
    return s == "true";
  }
  double Real(const models::yaml::Node& n, const std::string& what) const {
    if (n.kind != models::yaml::Kind::kScalar) Fail(n, what + " must be a number");
    char* end = nullptr;
    const double x = std::strtod(n.text.c_str(), &end);
    if (end == n.text.c_str() || *end != '\0' || !std::isfinite(x)) Fail(n, what + " must be a number, got '" + n.text + "'");
    return x;
  }
  std::vector<std::string> Strings(const models::yaml::Node& n, const std::string& what) const {
    if (n.kind != models::yaml::Kind::kSequence) Fail(n, what + " must be a list");
    std::vector<std::string> out;
    for (int i : n.items) {
      const models::yaml::Node& item = tree_.node(i);
      if (item.kind != models::yaml::Kind::kScalar) Fail(item, what + " must be a list of names");
      out.push_back(item.text);
    }
    return out;
  }
  std::vector<std::string> Strings(const std::string& key) const { return Strings(Get(key), "'" + key + "'"); }
  // a mapping of names to values
  std::vector<std::pair<std::string, const models::yaml::Node*>> Entries(const std::string& key) const {
    const models::yaml::Node& n = Get(key);
    std::vector<std::pair<std::string, const models::yaml::Node*>> out;
    if (n.kind == models::yaml::Kind::kNull) return out;
    if (n.kind != models::yaml::Kind::kMap) Fail(n, "'" + key + "' must be a mapping");
    for (std::size_t k = 0; k + 1 < n.items.size(); k += 2) {
      out.emplace_back(tree_.node(n.items[k]).text, &tree_.node(n.items[k + 1]));
    }
    return out;
  }
  const models::yaml::Node& node(int i) const { return tree_.node(i); }

 private:
  std::string file_;
  models::yaml::Tree tree_;
  std::map<std::string, int> keys_;
};

// "+ x" for what is new, "- x" for what is gone.
void DiffSets(const std::string& what, const std::vector<std::string>& baseline, const std::vector<std::string>& now,
              std::vector<std::string>& out) {
  const std::multiset<std::string> b(baseline.begin(), baseline.end()), n(now.begin(), now.end());
  for (const std::string& x : std::set<std::string>(n.begin(), n.end())) {
    if (n.count(x) > b.count(x)) out.push_back(what + ": + " + x + " (not in the baseline)");
  }
  for (const std::string& x : std::set<std::string>(b.begin(), b.end())) {
    if (b.count(x) > n.count(x)) out.push_back(what + ": - " + x + " (in the baseline, gone)");
  }
}

}  // namespace

std::string RunBaselineYaml(const RunReport& r, BaselineLevel level) {
  std::string y = "# cobuild run baseline: `cobuild run WORLD --baseline THIS_FILE` compares a run with it\n";
  y += "kind: run\n";
  y += std::string("level: ") + (level == BaselineLevel::kStrict ? "strict" : "completion") +
       "   # strict: also each robot's placement order and the final positions\n";
  y += "world: " + Quote(r.world) + "\n";
  y += "assembly: " + std::to_string(r.assembly) + "\ndelivery: " + std::to_string(r.delivery) + "\n";
  y += "seed: " + std::to_string(r.seed) + "\ncontroller: " + Quote(r.controller) + "\nordering: " + Quote(r.ordering) + "\n";
  y += std::string("physics: ") + (r.physics ? "true" : "false") + "\n";
  y += std::string("complete: ") + (r.complete ? "true" : "false") + "\n";
  y += "placed: " + std::to_string(r.placed) + "\nparts: " + std::to_string(r.parts) + "\n";
  y += "violations: " + List(Violations(r)) + "\n";
  if (level == BaselineLevel::kStrict) {
    y += "order:\n";
    for (const auto& [robot, parts] : Orders(r)) y += "  " + robot + ": " + List(parts) + "\n";
    y += "final_position_tolerance_m: " + Number(kDefaultTolerance) + "\n";
    y += "final_positions:" + std::string(r.final_positions.empty() ? " {}" : "") + "\n";
    for (const auto& [id, at] : r.final_positions) {
      y += "  " + Quote(id) + ": [" + Number(at.x()) + ", " + Number(at.y()) + ", " + Number(at.z()) + "]\n";
    }
  }
  return y;
}

std::string ValidationBaselineYaml(const ValidationReport& r) {
  std::string y = "# cobuild validate baseline: `cobuild validate FILE --baseline THIS_FILE` compares with it\n";
  y += "kind: validate\n";
  y += "source: " + Quote(r.source) + "\n";
  y += std::string("ok: ") + (r.ok ? "true" : "false") + "\n";
  std::vector<std::string> missing, superfluous;
  for (const auto& m : r.missing) missing.push_back(m.part);
  for (const auto& e : r.superfluous) superfluous.push_back(e.from + " -> " + e.to);
  y += "missing: " + List(missing) + "\n";
  y += "superfluous: " + List(superfluous) + "\n";
  y += "unreachable: " + List(r.unreachable) + "\n";
  y += "unstable: " + List(r.unstable) + "\n";
  return y;
}

std::vector<std::string> CompareRunBaseline(const std::string& text, const std::string& file, const RunReport& r) {
  const Reader in(text, file);
  in.Expect({"kind", "level", "world", "assembly", "delivery", "seed", "controller", "ordering", "physics", "complete",
             "placed", "parts", "violations", "order", "final_position_tolerance_m", "final_positions"});
  if (in.Scalar("kind") != "run") in.Fail(in.Get("kind"), "this is a '" + in.Scalar("kind") + "' baseline, not a run's");
  const std::string level = in.Scalar("level");
  if (level != "strict" && level != "completion") in.Fail(in.Get("level"), "'level' must be strict or completion");
  std::vector<std::string> out;
  const bool complete = in.Bool("complete");
  if (complete != r.complete) {
    out.push_back(std::string("complete: ") + (r.complete ? "true" : "false") + ", baseline " + (complete ? "true" : "false") +
                  " (placed " + std::to_string(r.placed) + " of " + std::to_string(r.parts) + ", baseline " +
                  in.Scalar("placed") + " of " + in.Scalar("parts") + ")");
  } else if (in.Scalar("parts") != std::to_string(r.parts) || in.Scalar("placed") != std::to_string(r.placed)) {
    out.push_back("placed " + std::to_string(r.placed) + " of " + std::to_string(r.parts) + ", baseline " +
                  in.Scalar("placed") + " of " + in.Scalar("parts"));
  }
  DiffSets("violations", in.Strings("violations"), Violations(r), out);
  if (level != "strict") return out;
  // each robot's placements, in order: the first place where they part
  const auto orders = Orders(r);
  std::set<std::string> robots;
  for (const auto& [robot, node] : in.Entries("order")) {
    robots.insert(robot);
    const std::vector<std::string> was = in.Strings(*node, "the order of " + robot);
    const auto it = orders.find(robot);
    const std::vector<std::string> now = it == orders.end() ? std::vector<std::string>{} : it->second;
    for (std::size_t k = 0; k < std::max(was.size(), now.size()); ++k) {
      if (k < was.size() && k < now.size() && was[k] == now[k]) continue;
      out.push_back("order of " + robot + ": placement " + std::to_string(k + 1) + " is " +
                    (k < now.size() ? now[k] : "none") + ", baseline " + (k < was.size() ? was[k] : "none") + " (" +
                    std::to_string(now.size()) + " placements, baseline " + std::to_string(was.size()) + ")");
      break;
    }
  }
  for (const auto& [robot, parts] : orders) {
    if (!robots.count(robot) && !parts.empty()) out.push_back("order of " + robot + ": not in the baseline");
  }
  // final positions, within the tolerance
  const double tolerance = in.Has("final_position_tolerance_m")
                               ? in.Real(in.Get("final_position_tolerance_m"), "'final_position_tolerance_m'")
                               : kDefaultTolerance;
  std::map<std::string, Eigen::Vector3d> now;
  for (const auto& [id, at] : r.final_positions) now[id] = at;
  for (const auto& [id, node] : in.Entries("final_positions")) {
    if (node->kind != models::yaml::Kind::kSequence || node->items.size() != 3) {
      in.Fail(*node, "the final position of " + id + " must be [x, y, z]");
    }
    const Eigen::Vector3d was(in.Real(in.node(node->items[0]), "x"), in.Real(in.node(node->items[1]), "y"),
                              in.Real(in.node(node->items[2]), "z"));
    const auto it = now.find(id);
    if (it == now.end()) {
      out.push_back(id + ": no final position (not placed, or physics off); baseline (" + Number(was.x()) + ", " +
                    Number(was.y()) + ", " + Number(was.z()) + ")");
      continue;
    }
    const double d = (it->second - was).norm();
    if (d > tolerance) {
      char line[256];
      std::snprintf(line, sizeof line,
                    "%s: final position (%.4f, %.4f, %.4f) m is %.4f m from the baseline's (%.4f, %.4f, %.4f), "
                    "tolerance %.4f m",
                    id.c_str(), it->second.x(), it->second.y(), it->second.z(), d, was.x(), was.y(), was.z(), tolerance);
      out.push_back(line);
    }
    now.erase(it);
  }
  for (const auto& [id, at] : now) out.push_back(id + ": a final position, none in the baseline");
  return out;
}

std::vector<std::string> CompareValidationBaseline(const std::string& text, const std::string& file,
                                                   const ValidationReport& r) {
  const Reader in(text, file);
  in.Expect({"kind", "source", "ok", "missing", "superfluous", "unreachable", "unstable"});
  if (in.Scalar("kind") != "validate") {
    in.Fail(in.Get("kind"), "this is a '" + in.Scalar("kind") + "' baseline, not a validation's");
  }
  std::vector<std::string> out;
  const bool ok = in.Bool("ok");
  if (ok != r.ok) out.push_back(std::string("ok: ") + (r.ok ? "true" : "false") + ", baseline " + (ok ? "true" : "false"));
  std::vector<std::string> missing, superfluous;
  for (const auto& m : r.missing) missing.push_back(m.part);
  for (const auto& e : r.superfluous) superfluous.push_back(e.from + " -> " + e.to);
  DiffSets("missing dependency", in.Strings("missing"), missing, out);
  DiffSets("superfluous edge", in.Strings("superfluous"), superfluous, out);
  DiffSets("unreachable", in.Strings("unreachable"), r.unreachable, out);
  DiffSets("unstable", in.Strings("unstable"), r.unstable, out);
  return out;
}

}  // namespace cobuild::engine
