#include "models/mesh_loader.h"

#include <algorithm>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <system_error>

namespace cobuild::models {
namespace {

std::string Lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return text;
}

// Appends the meshes of `node` and its children, transformed to the root frame.
void Collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, double scale,
             TriangleMesh& out, const std::string& path, const SourceLocation& where) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
    if (out.vertices.size() + mesh.mNumVertices > MeshLimits::kMaxVertices) {
      throw InputError(where, "mesh '" + path + "' has more than " +
                                  std::to_string(MeshLimits::kMaxVertices) + " vertices");
    }
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
      const aiVector3D& raw = mesh.mVertices[i];
      const aiVector3D p = transform * raw;
      const Eigen::Vector3d v = scale * Eigen::Vector3d(p.x, p.y, p.z);
      if (!v.allFinite()) {
        throw InputError(where, "mesh '" + path + "' has a vertex that is not a finite number (vertex " +
                                    std::to_string(out.vertices.size() + 1) + ": " + Readable(raw.x) + ", " +
                                    Readable(raw.y) + ", " + Readable(raw.z) + ")");
      }
      out.vertices.push_back(v.cast<float>());
      out.bounds.extend(v);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by triangulation
      out.triangles.push_back({base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    Collect(scene, *node.mChildren[c], transform, scale, out, path, where);
  }
}

}  // namespace

void OrientOutward(TriangleMesh& mesh) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  mesh.closed = std::all_of(directed.begin(), directed.end(), [&](const auto& entry) {
    const auto back = directed.find({entry.first.second, entry.first.first});
    return entry.second == 1 && back != directed.end() && back->second == 1;
  });
  if (!mesh.closed) return;
  const Eigen::Vector3d c = mesh.bounds.center();  // about the middle: less rounding
  double six_volume = 0.0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>() - c, b = mesh.vertices[t[1]].cast<double>() - c,
                          d = mesh.vertices[t[2]].cast<double>() - c;
    six_volume += a.dot(b.cross(d));
  }
  if (six_volume < 0.0) {
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
    mesh.winding_reversed = true;
  }
  mesh.volume = std::abs(six_volume) / 6.0;
}

TriangleMesh LoadMesh(const std::string& path, double scale, const SourceLocation& where) {
  const std::string ext = Lower(std::filesystem::path(path).extension().string());
  if (ext != ".stl" && ext != ".obj" && ext != ".ply" && ext != ".gltf" && ext != ".glb") {
    throw InputError(where, "mesh '" + path + "' has an unsupported format '" + ext +
                                "' (supported: .stl .obj .ply .gltf .glb)");
  }
  if (!(scale > 0.0) || !std::isfinite(scale)) {
    throw InputError(where, "mesh scale must be positive, got " + Readable(scale));
  }
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(where, "cannot read mesh '" + path + "': " + ec.message());
  if (bytes > MeshLimits::kMaxFileBytes) {
    throw InputError(where, "mesh '" + path + "' is " + std::to_string(bytes) + " bytes (limit " +
                                std::to_string(MeshLimits::kMaxFileBytes) + ")");
  }

  Assimp::Importer importer;
  // keep only what we use, so that post-processing has less to do
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                              aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                  aiComponent_COLORS | aiComponent_TEXCOORDS |
                                  aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
                                  aiComponent_TEXTURES | aiComponent_LIGHTS | aiComponent_CAMERAS |
                                  aiComponent_MATERIALS);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const unsigned flags = aiProcess_ValidateDataStructure | aiProcess_RemoveComponent |
                         aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                         aiProcess_FindDegenerates | aiProcess_SortByPType;
  const aiScene* scene = importer.ReadFile(path, flags);
  if (scene == nullptr || scene->mRootNode == nullptr ||
      (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0) {
    std::string reason = importer.GetErrorString();
    if (reason.empty()) reason = "the file holds no complete scene";
    throw InputError(where, "cannot load mesh '" + path + "': " + reason);
  }
  TriangleMesh mesh;
  mesh.path = path;
  mesh.scale = scale;
  Collect(*scene, *scene->mRootNode, aiMatrix4x4(), scale, mesh, path, where);
  if (mesh.triangles.empty()) {
    throw InputError(where, "mesh '" + path + "' has no triangles");
  }
  mesh.where = where;
  OrientOutward(mesh);
  const Eigen::Vector3d size = mesh.bounds.sizes();
  if (size.maxCoeff() > MeshLimits::kMaxExtent) {
    throw InputError(where, "mesh '" + path + "' is " + Readable(size.maxCoeff()) +
                                " m across (limit " + Readable(MeshLimits::kMaxExtent) +
                                " m); check 'scale'");
  }
  // a mesh is degenerate when it has no extent in two directions (a point or a line)
  std::array<double, 3> sides{size.x(), size.y(), size.z()};
  std::sort(sides.begin(), sides.end());
  if (sides[2] < MeshLimits::kMinExtent || sides[1] < MeshLimits::kMinExtent) {
    throw InputError(where, "mesh '" + path + "' is degenerate (extent " + Readable(size.x()) +
                                " x " + Readable(size.y()) + " x " +
                                Readable(size.z()) + " m)");
  }
  return mesh;
}

}  // namespace cobuild::models
