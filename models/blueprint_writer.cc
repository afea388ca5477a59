#include "models/blueprint_writer.h"

#include <algorithm>
#include <charconv>
#include <type_traits>

namespace cobuild::models {
namespace {

bool PlainSafe(const std::string& text) {
  if (text.empty()) return false;
  return std::all_of(text.begin(), text.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
           ch == '_' || ch == '.' || ch == '-' || ch == '/';
  });
}

std::string Quoted(const std::string& text) {
  if (PlainSafe(text) && text != "true" && text != "false" && text != "null") return text;
  std::string out = "\"";
  for (char ch : text) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

template <class V>
std::string List(const V& values) {
  std::string out = "[";
  for (int i = 0; i < static_cast<int>(values.size()); ++i) {
    if (i) out += ", ";
    if constexpr (std::is_same_v<typename V::Scalar, float>) {
      char buf[32];  // shortest form that reads back to the same float
      auto [end, ec] = std::to_chars(buf, buf + sizeof buf, values[i]);
      out += std::string(buf, end);
    } else {
      out += FormatNumber(values[i]);
    }
  }
  return out + "]";
}

std::string IdList(const Blueprint& bp, const std::vector<PartIndex>& ids) {
  std::string out = "[";
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (i) out += ", ";
    out += bp.part(ids[i]).id;
  }
  return out + "]";
}

}  // namespace

std::string FormatNumber(double value) {
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, end);
}

std::string BlueprintToYaml(const Blueprint& bp) {
  std::string out = "format_version: 1\nname: " + Quoted(bp.name()) + "\ntypes:\n";
  for (const PartType& type : bp.types()) {
    out += "  " + Quoted(type.name) + ": {";
    if (const auto* box = std::get_if<Box>(&type.shape)) {
      out += "box: " + List(box->extents);
    } else if (const auto* cylinder = std::get_if<Cylinder>(&type.shape)) {
      out += "cylinder: {radius: " + FormatNumber(cylinder->radius) +
             ", length: " + FormatNumber(cylinder->length) + "}";
    } else {
      const auto& mesh = std::get<TriangleMesh>(type.shape);
      out += "mesh: " + Quoted(mesh.source_path.empty() ? mesh.path : mesh.source_path);
      if (mesh.scale != 1.0) out += ", scale: " + FormatNumber(mesh.scale);
    }
    out += ", mass: " + FormatNumber(type.mass);
    out += ", friction: " + FormatNumber(type.friction);
    out += ", color: " + List(type.color);
    out += "}\n";
  }
  const bool all_entries = std::all_of(bp.parts().begin(), bp.parts().end(), [](const Part& p) {
    return p.entry && p.access_from.empty();
  });
  out += "parts:\n";
  for (const Part& p : bp.parts()) {
    out += "  - {id: " + p.id + ", type: " + Quoted(bp.types()[p.type].name) + ", at: " + List(p.position);
    if (!p.rotation.isApprox(Eigen::Quaterniond::Identity(), 0.0)) {
      const Eigen::Vector4d q(p.rotation.w(), p.rotation.x(), p.rotation.y(), p.rotation.z());
      out += ", quat: " + List(q);
    }
    if (!p.needs.empty()) out += ", needs: " + IdList(bp, p.needs);
    if (!all_entries) {
      if (p.entry) out += ", entry: true";
      out += ", access_from: " + IdList(bp, p.access_from);
    }
    if (p.fasten) out += ", fasten: true";
    out += "}\n";
  }
  return out;
}

}  // namespace cobuild::models
