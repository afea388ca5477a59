#pragma once
// How a mesh part is simulated: as convex pieces. Bullet collides convex
// shapes (and compounds of them), so a concave mesh (a cradle, a U-channel)
// is split by HACD, Bullet's hierarchical approximate convex decomposition
// (libbullet-extras-dev); a convex mesh stays one piece. HACD's and Bullet's
// types stay inside this module's .cc.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "models/blueprint.h"

namespace cobuild::engine {

/// Throws models::InputError, at the blueprint's line naming the file, for a
/// mesh the physics checks cannot simulate as a solid: open or inconsistently
/// wound (TriangleMesh::closed), flat (a side under 0.1 mm), or enclosing no
/// volume. Meshes are fine for rendering alone (--no-physics).
void CheckMeshesForPhysics(const models::Blueprint& blueprint);

/// The volume of the convex hull of the mesh's vertices, m^3 (0 when flat).
double HullVolume(const models::TriangleMesh& mesh);

/// A closed mesh whose volume (TriangleMesh::volume) is under 99 % of its
/// hull's is concave; an open mesh counts as convex (its inside is not
/// defined; the physics checks refuse it: CheckMeshesForPhysics).
bool IsConcave(const models::TriangleMesh& mesh);

/// The point sets of the convex pieces the mesh is simulated as, relative to
/// `origin`: for a convex mesh, one piece (all its vertices); for a concave
/// one, HACD's clusters, leaving out flat ones (HACD returns some for single
/// faces; the solid clusters cover those faces). Deterministic.
std::vector<std::vector<Eigen::Vector3d>> ConvexPieces(const models::TriangleMesh& mesh, const Eigen::Vector3d& origin);

}  // namespace cobuild::engine
