#include "engine/convex_decomposition.h"

#include <HACD/hacdHACD.h>
#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <cstdint>
#include <mutex>
#include <tuple>
#include <utility>

#include "models/error.h"
#include "models/mesh_loader.h"

namespace cobuild::engine {
namespace {

constexpr double kConcaveVolumeRatio = 0.99;  // mesh volume below this share of its hull's: concave
// HACD scales the mesh to 1000 units across; a cluster whose surface is
// further than this from its hull is split (10 units: 1 % of the size)
constexpr double kHacdConcavity = 10.0;
constexpr double kFlatPiece = 1e-6;  // a piece whose hull has less than this share of the mesh's hull volume is flat

double SignedVolume(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return a.dot(b.cross(c)) / 6.0;
}

double HullVolumeOf(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 4) return 0.0;
  std::vector<double> coords;
  coords.reserve(3 * points.size());
  for (const auto& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  btConvexHullComputer hull;
  hull.compute(coords.data(), 3 * sizeof(double), static_cast<int>(points.size()), 0.0, 0.0);
  auto at = [&](int v) { return Eigen::Vector3d(hull.vertices[v].x(), hull.vertices[v].y(), hull.vertices[v].z()); };
  double volume = 0.0;
  for (int f = 0; f < hull.faces.size(); ++f) {
    // each face is a loop of edges: a fan from its first vertex
    const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
    const int apex = first->getSourceVertex();
    for (const btConvexHullComputer::Edge* e = first->getNextEdgeOfFace(); e->getTargetVertex() != apex;
         e = e->getNextEdgeOfFace()) {
      volume += SignedVolume(at(apex), at(e->getSourceVertex()), at(e->getTargetVertex()));
    }
  }
  return std::abs(volume);
}

std::vector<Eigen::Vector3d> Vertices(const models::TriangleMesh& mesh, const Eigen::Vector3d& origin) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) out.push_back(v.cast<double>() - origin);
  return out;
}

}  // namespace

void CheckMeshesForPhysics(const models::Blueprint& blueprint) {
  for (const models::PartType& type : blueprint.types()) {
    const auto* mesh = std::get_if<models::TriangleMesh>(&type.shape);
    if (mesh == nullptr) continue;
    const std::string name = "mesh '" + mesh->source_path + "' of type '" + type.name + "'";
    const Eigen::Vector3d size = mesh->bounds.sizes();
    const auto fail = [&](const std::string& what) {
      throw models::InputError(mesh->where, name + " " + what + "; the physics checks simulate parts as solids "
                                                               "(fix the mesh, or --no-physics to only draw it)");
    };
    if (size.minCoeff() < models::MeshLimits::kMinExtent) {
      fail("is flat (" + models::Readable(size.x()) + " x " + models::Readable(size.y()) + " x " +
           models::Readable(size.z()) + " m)");
    }
    if (!mesh->closed) fail("is not a closed surface (an edge is not shared by exactly two triangles wound oppositely)");
    if (mesh->volume < 1e-6 * size.prod()) fail("encloses no volume");
  }
}

double HullVolume(const models::TriangleMesh& mesh) { return HullVolumeOf(Vertices(mesh, mesh.bounds.center())); }

bool IsConcave(const models::TriangleMesh& mesh) {
  return mesh.closed && mesh.volume < kConcaveVolumeRatio * HullVolume(mesh);
}

namespace {

std::vector<std::vector<Eigen::Vector3d>> Decompose(const models::TriangleMesh& mesh, const Eigen::Vector3d& origin) {
  std::vector<Eigen::Vector3d> all = Vertices(mesh, origin);
  if (!IsConcave(mesh)) return {std::move(all)};
  std::vector<HACD::Vec3<HACD::Real>> points;
  points.reserve(all.size());
  for (const auto& p : all) points.emplace_back(p.x(), p.y(), p.z());
  std::vector<HACD::Vec3<long>> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.emplace_back(long{t[0]}, long{t[1]}, long{t[2]});
  HACD::HACD hacd;
  hacd.SetPoints(points.data());
  hacd.SetNPoints(points.size());
  hacd.SetTriangles(triangles.data());
  hacd.SetNTriangles(triangles.size());
  hacd.SetCompacityWeight(0.1);
  hacd.SetVolumeWeight(0.0);
  hacd.SetNClusters(1);
  hacd.SetNVerticesPerCH(64);
  hacd.SetConcavity(kHacdConcavity);
  // the concavity of a coarse mesh (a few large faces) is only seen with
  // sample points on its faces and edges
  hacd.SetAddExtraDistPoints(true);
  hacd.SetAddNeighboursDistPoints(true);
  hacd.SetAddFacesPoints(true);
  hacd.Compute();
  const double whole = HullVolumeOf(all);
  std::vector<std::vector<Eigen::Vector3d>> pieces;
  for (std::size_t c = 0; c < hacd.GetNClusters(); ++c) {
    std::vector<HACD::Vec3<HACD::Real>> hull_points(hacd.GetNPointsCH(c));
    std::vector<HACD::Vec3<long>> hull_triangles(hacd.GetNTrianglesCH(c));
    hacd.GetCH(c, hull_points.data(), hull_triangles.data());
    std::vector<Eigen::Vector3d> piece;
    for (const auto& p : hull_points) piece.emplace_back(p.X(), p.Y(), p.Z());
    if (HullVolumeOf(piece) > kFlatPiece * whole) pieces.push_back(std::move(piece));
  }
  if (pieces.empty()) return {std::move(all)};  // nothing solid came out: the hull, as for a convex mesh
  return pieces;
}

}  // namespace

std::vector<std::vector<Eigen::Vector3d>> ConvexPieces(const models::TriangleMesh& mesh, const Eigen::Vector3d& origin) {
  // every check builds a fresh Bullet world: the pieces of a mesh (by its
  // contents) are computed once per process
  std::uint64_t hash = 1469598103934665603ULL;  // FNV-1a over vertices and triangles
  auto mix = [&](const void* data, std::size_t bytes) {
    for (std::size_t i = 0; i < bytes; ++i) hash = (hash ^ static_cast<const unsigned char*>(data)[i]) * 1099511628211ULL;
  };
  mix(mesh.vertices.data(), mesh.vertices.size() * sizeof(mesh.vertices[0]));
  mix(mesh.triangles.data(), mesh.triangles.size() * sizeof(mesh.triangles[0]));
  using Key = std::tuple<std::uint64_t, double, double, double>;
  static std::mutex mutex;
  static std::map<Key, std::vector<std::vector<Eigen::Vector3d>>> memo;
  const Key key{hash, origin.x(), origin.y(), origin.z()};
  {
    const std::lock_guard lock(mutex);
    if (const auto it = memo.find(key); it != memo.end()) return it->second;
  }
  auto pieces = Decompose(mesh, origin);
  const std::lock_guard lock(mutex);
  return memo.emplace(key, std::move(pieces)).first->second;
}

}  // namespace cobuild::engine
