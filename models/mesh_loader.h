#pragma once

#include <cstddef>
#include <string>

#include "models/blueprint.h"

namespace cobuild::models {

/// Limits on mesh files: anything beyond them is refused with a clear error.
struct MeshLimits {
  static constexpr std::size_t kMaxFileBytes = std::size_t{64} << 20;  ///< 64 MiB
  static constexpr std::size_t kMaxVertices = 1'000'000;
  static constexpr double kMaxExtent = 100.0;  ///< m, after scaling
  static constexpr double kMinExtent = 1.0e-4;  ///< m, the largest side must exceed it
};

/// Loads a triangle mesh with assimp (STL, OBJ, PLY, glTF/GLB only), with
/// validation post-processing, all meshes of the file merged and scaled.
/// `where` is the place in the blueprint that names the file.
/// Throws InputError naming the mesh file for a missing, unreadable, unsupported,
/// empty, degenerate or oversized mesh; never crashes on a bad file.
TriangleMesh LoadMesh(const std::string& path, double scale, const SourceLocation& where);

/// Sets `closed` (each directed edge matched once by its reverse: a closed,
/// consistently wound surface) and, when closed, `volume`; a closed mesh
/// with negative signed volume (triangles facing inward, as some STL
/// exporters write them) has every triangle reversed (`winding_reversed`).
/// LoadMesh calls it; so does code that builds a mesh itself.
void OrientOutward(TriangleMesh& mesh);

}  // namespace cobuild::models
