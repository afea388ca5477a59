#include "engine/bullet_scene.h"

#include <LinearMath/btConvexHullComputer.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <tuple>
#include <variant>

#include "engine/convex_decomposition.h"
#include "models/error.h"

// Bullet's, in BulletCollision/BroadphaseCollision/btDbvtBroadphase.cpp
extern btScalar gDbvtMargin;

namespace cobuild::engine {
namespace {

btVector3 Bt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d Eg(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btQuaternion Bt(const Eigen::Quaterniond& q) { return {q.x(), q.y(), q.z(), q.w()}; }
Eigen::Quaterniond Eg(const btQuaternion& q) { return {q.w(), q.x(), q.y(), q.z()}; }

// A sweep that ignores the ground plane (robots drive on it).
struct SweepCallback : btCollisionWorld::ClosestConvexResultCallback {
  SweepCallback(const btVector3& from, const btVector3& to, const btCollisionObject* ground)
      : ClosestConvexResultCallback(from, to), ground_(ground) {}
  bool needsCollision(btBroadphaseProxy* proxy) const override {
    if (static_cast<const btCollisionObject*>(proxy->m_clientObject) == ground_) return false;
    return ClosestConvexResultCallback::needsCollision(proxy);
  }
  const btCollisionObject* ground_;
};

// Bullet's default pools hold 4096 manifolds and algorithms, allocated (and
// touched) for every world; beyond a pool Bullet allocates on the heap.
btDefaultCollisionConstructionInfo Pools(int capacity) {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = capacity;
  info.m_defaultMaxCollisionAlgorithmPoolSize = capacity;
  return info;
}

// Bullet's broadphase fattens the bounds of moving bodies by gDbvtMargin
// (5 cm) so that its tree is updated less often. Bodies in a check move by
// millimetres, and 5 cm pairs each of them with every body within 14 cm: a
// manifold each, that the narrow phase visits every step. 5 mm keeps the
// pairs to the neighbours.
constexpr btScalar kBroadphaseMargin = 0.005;

// btCollisionObject::getUserIndex2 of the ground and the walls (a body's is 0)
constexpr int kStaticTag = 1;

}  // namespace

struct ScenePools::Impl {
  explicit Impl(int capacity) : config(Pools(capacity)) {}
  btDefaultCollisionConfiguration config;
};

ScenePools::ScenePools(int capacity) : impl_(std::make_unique<Impl>(capacity)) {}
ScenePools::~ScenePools() = default;

struct BulletScene::Impl {
  SceneSettings settings;
  std::unique_ptr<btDefaultCollisionConfiguration> own_config;  // without shared pools
  btDefaultCollisionConfiguration& config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::map<int, btCollisionShape*> type_shapes;
  std::map<int, Eigen::Vector3d> type_offsets;  // part frame -> centre of mass (meshes)
  std::vector<std::unique_ptr<btDefaultMotionState>> motion_states;
  std::vector<std::unique_ptr<btRigidBody>> statics;  // ground and walls
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::vector<Eigen::Vector3d> body_offsets;
  std::vector<char> present;  // per body: in the world
  std::vector<std::unique_ptr<btTypedConstraint>> joints;
  double time{0.0};

  // a scene of its own needs few contacts: small pools
  Impl(const SceneSettings& s, ScenePools* pools)
      : settings(s),
        own_config(pools ? nullptr : std::make_unique<btDefaultCollisionConfiguration>(Pools(256))),
        config(pools ? pools->impl_->config : *own_config) {}

  ~Impl() {
    for (auto& j : joints) world.removeConstraint(j.get());
    for (std::size_t k = 0; k < bodies.size(); ++k) {
      if (present[k]) world.removeRigidBody(bodies[k].get());
    }
    for (auto& b : statics) world.removeRigidBody(b.get());
  }

  btRigidBody* AddStatic(btCollisionShape* shape, const btTransform& at, double friction) {
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape);
    info.m_startWorldTransform = at;
    info.m_friction = friction;
    info.m_restitution = 0.0;
    statics.push_back(std::make_unique<btRigidBody>(info));
    // the ground, then the walls in the world's order (OverlapsOf)
    statics.back()->setUserIndex(static_cast<int>(statics.size()) - 2);
    statics.back()->setUserIndex2(kStaticTag);
    world.addRigidBody(statics.back().get());
    return statics.back().get();
  }

  // A convex hull of the points shrunk by the collision margin, which Bullet
  // adds around a hull: the collision surface is the mesh's own, as a box's is.
  std::unique_ptr<btConvexHullShape> HullShape(const std::vector<Eigen::Vector3d>& points) const {
    std::vector<double> coords;
    coords.reserve(3 * points.size());
    for (const auto& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
    btConvexHullComputer computer;
    const btScalar shrunk =
        computer.compute(coords.data(), 3 * sizeof(double), static_cast<int>(points.size()), settings.margin, 0.25);
    auto hull = std::make_unique<btConvexHullShape>();
    for (int k = 0; k < computer.vertices.size(); ++k) hull->addPoint(computer.vertices[k], false);
    hull->recalcLocalAabb();
    hull->optimizeConvexHull();
    hull->setMargin(std::max<btScalar>(shrunk, 0.0));
    return hull;
  }

  btCollisionShape* ShapeFor(const models::PartType& type, int type_index) {
    auto it = type_shapes.find(type_index);
    if (it != type_shapes.end()) return it->second;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    std::unique_ptr<btCollisionShape> shape;
    if (const auto* box = std::get_if<models::Box>(&type.shape)) {
      shape = std::make_unique<btBoxShape>(Bt(0.5 * box->extents + Eigen::Vector3d::Constant(settings.box_skin)));
    } else if (const auto* cylinder = std::get_if<models::Cylinder>(&type.shape)) {
      shape = std::make_unique<btCylinderShapeZ>(btVector3(cylinder->radius, cylinder->radius, 0.5 * cylinder->length));
    } else {
      // the mesh's convex pieces (one for a convex mesh) about its bounds'
      // centre, which is the body frame (its centre of mass); a concave mesh
      // is a compound of its pieces, with the inertia of its bounding box
      const auto& mesh = std::get<models::TriangleMesh>(type.shape);
      offset = mesh.bounds.center();
      std::vector<std::vector<Eigen::Vector3d>> pieces = ConvexPieces(mesh, offset);
      if (pieces.size() == 1) {
        shape = HullShape(pieces[0]);
      } else {
        auto compound = std::make_unique<btCompoundShape>();
        btTransform identity;
        identity.setIdentity();
        for (const auto& piece : pieces) {
          shapes.push_back(HullShape(piece));
          compound->addChildShape(identity, shapes.back().get());
        }
        shape = std::move(compound);
      }
    }
    if (shape->getShapeType() == BOX_SHAPE_PROXYTYPE || shape->getShapeType() == CYLINDER_SHAPE_PROXYTYPE) {
      shape->setMargin(settings.margin);
    }
    btCollisionShape* raw = shape.get();
    shapes.push_back(std::move(shape));
    type_shapes[type_index] = raw;
    type_offsets[type_index] = offset;
    return raw;
  }
};

BulletScene::BulletScene(const models::World& world, const SceneSettings& settings, ScenePools* pools)
    : impl_(std::make_unique<Impl>(settings, pools)) {
  gDbvtMargin = kBroadphaseMargin;  // before the first body goes in
  auto& w = impl_->world;
  w.setGravity(btVector3(0, 0, -9.81));
  w.getSolverInfo().m_numIterations = settings.solver_iterations;
  auto ground = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0);
  btTransform identity;
  identity.setIdentity();
  impl_->AddStatic(ground.get(), identity, settings.ground_friction);
  impl_->shapes.push_back(std::move(ground));
  for (const models::Wall& wall : world.walls) {
    auto box = std::make_unique<btBoxShape>(Bt(0.5 * wall.extents));
    box->setMargin(settings.margin);
    btTransform at(Bt(wall.rotation), Bt(wall.position));
    impl_->AddStatic(box.get(), at, settings.ground_friction);
    impl_->shapes.push_back(std::move(box));
  }
}

BulletScene::~BulletScene() = default;

int BulletScene::AddPart(const models::PartType& type, int type_index, const Pose& pose, bool dynamic) {
  btCollisionShape* shape = impl_->ShapeFor(type, type_index);
  const Eigen::Vector3d offset = impl_->type_offsets[type_index];
  const double mass = dynamic ? type.mass : 0.0;
  btVector3 inertia(0, 0, 0);
  if (dynamic) shape->calculateLocalInertia(mass, inertia);
  btTransform at(Bt(pose.rotation), Bt(pose.position + pose.rotation * offset));
  impl_->motion_states.push_back(std::make_unique<btDefaultMotionState>(at));
  btRigidBody::btRigidBodyConstructionInfo info(mass, impl_->motion_states.back().get(), shape, inertia);
  info.m_friction = type.friction;
  info.m_restitution = 0.0;
  auto body = std::make_unique<btRigidBody>(info);
  body->setUserIndex(static_cast<int>(impl_->bodies.size()));
  if (dynamic && !impl_->settings.allow_sleeping) body->setActivationState(DISABLE_DEACTIVATION);
  impl_->world.addRigidBody(body.get());
  impl_->bodies.push_back(std::move(body));
  impl_->body_offsets.push_back(offset);
  impl_->present.push_back(1);
  return static_cast<int>(impl_->bodies.size()) - 1;
}

void BulletScene::MoveFixed(int body, const Pose& pose) {
  btRigidBody& b = *impl_->bodies[body];
  COBUILD_DEMAND(b.getInvMass() == 0.0);
  const btTransform at(Bt(pose.rotation), Bt(pose.position + pose.rotation * impl_->body_offsets[body]));
  b.setWorldTransform(at);
  if (b.getMotionState() != nullptr) b.getMotionState()->setWorldTransform(at);
  if (impl_->present[body]) impl_->world.updateSingleAabb(&b);
}

void BulletScene::SetPresent(int body, bool present) {
  if (static_cast<bool>(impl_->present[body]) == present) return;
  impl_->present[body] = present ? 1 : 0;
  if (present) impl_->world.addRigidBody(impl_->bodies[body].get());
  else impl_->world.removeRigidBody(impl_->bodies[body].get());
}

void BulletScene::Fasten(int a, int b, double strength_n) {
  btRigidBody& ra = *impl_->bodies[a];
  btRigidBody& rb = *impl_->bodies[b];
  btTransform frame_a;
  frame_a.setIdentity();
  const btTransform frame_b = rb.getWorldTransform().inverse() * ra.getWorldTransform();
  auto joint = std::make_unique<btFixedConstraint>(ra, rb, frame_a, frame_b);
  joint->setBreakingImpulseThreshold(strength_n * impl_->settings.dt);
  impl_->world.addConstraint(joint.get(), true);
  impl_->joints.push_back(std::move(joint));
}

bool BulletScene::JointIntact(int k) const { return impl_->joints[k]->isEnabled(); }

void BulletScene::Step() {
  const int substeps = std::max(impl_->settings.substeps, 1);
  impl_->world.stepSimulation(impl_->settings.dt, substeps, impl_->settings.dt / substeps);
  impl_->time += impl_->settings.dt;
}

double BulletScene::time() const { return impl_->time; }

Pose BulletScene::PoseOf(int body) const {
  const btRigidBody& b = *impl_->bodies[body];
  btTransform t;
  if (b.getMotionState() != nullptr) b.getMotionState()->getWorldTransform(t);
  else t = b.getWorldTransform();
  Pose pose;
  pose.rotation = Eg(t.getRotation()).normalized();
  pose.position = Eg(t.getOrigin()) - pose.rotation * impl_->body_offsets[body];
  return pose;
}

Eigen::Vector3d BulletScene::LinearVelocity(int body) const { return Eg(impl_->bodies[body]->getLinearVelocity()); }
Eigen::Vector3d BulletScene::AngularVelocity(int body) const { return Eg(impl_->bodies[body]->getAngularVelocity()); }

std::vector<BulletScene::Overlap> BulletScene::OverlapsOf(int body, double depth) const {
  struct Deepest : btCollisionWorld::ContactResultCallback {
    const btCollisionObject* self;
    std::map<std::pair<bool, int>, double> found;  // (wall, index) -> depth
    btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                             const btCollisionObjectWrapper* b, int, int) override {
      const btCollisionObject* other = a->getCollisionObject() == self ? b->getCollisionObject() : a->getCollisionObject();
      const bool is_static = other->getUserIndex2() == kStaticTag;
      if (is_static && other->getUserIndex() < 0) return 0;  // the ground
      double& d = found[{is_static, other->getUserIndex()}];
      d = std::max(d, static_cast<double>(-cp.getDistance()));
      return 0;
    }
  } deepest;
  btRigidBody& b = *impl_->bodies[body];
  deepest.self = &b;
  impl_->world.contactTest(&b, deepest);
  std::vector<Overlap> out;
  for (const auto& [key, d] : deepest.found) {
    if (d > depth) out.push_back({key.second, key.first, d});
  }
  return out;
}

void CheckSolidsApart(const models::World& world) {
  const models::Blueprint& bp = *world.blueprint;
  auto boxed = [&](models::PartIndex v) { return std::holds_alternative<models::Box>(bp.type_of(v).shape); };
  bool any = false;
  for (models::PartIndex v = 0; v < bp.size() && !any; ++v) any = !boxed(v);
  if (!any) return;
  BulletScene scene(world, SceneSettings{});
  for (models::PartIndex v = 0; v < bp.size(); ++v) {
    const models::Part& part = bp.part(v);
    scene.AddPart(bp.type_of(v), part.type, {part.position, part.rotation}, false);  // handle v
  }
  // the pair named: the one whose later part comes first in the file (a
  // wall counts as coming before every part)
  constexpr double tol = models::BlueprintLimits::kMaxOverlap;
  struct Found {
    models::PartIndex later{std::numeric_limits<models::PartIndex>::max()};
    int earlier{0};
    bool wall{false};
    double depth{0.0};
    auto key() const { return std::tuple{later, !wall, earlier}; }
  } found;
  for (models::PartIndex v = 0; v < bp.size(); ++v) {
    if (boxed(v)) continue;
    for (const BulletScene::Overlap& o : scene.OverlapsOf(v, tol)) {
      Found f{v, o.other, o.wall, o.depth};
      if (!o.wall && o.other > v) f = {o.other, v, false, o.depth};
      if (f.key() < found.key()) found = f;
    }
  }
  if (found.later == std::numeric_limits<models::PartIndex>::max()) return;
  const models::Part& later = bp.part(found.later);
  auto is_mesh = [&](models::PartIndex v) { return std::holds_alternative<models::TriangleMesh>(bp.type_of(v).shape); };
  const bool mesh = is_mesh(found.later) || (!found.wall && is_mesh(found.earlier));
  const std::string simulated =
      std::string(" as the physics checks simulate them") + (mesh ? " (a mesh as its convex pieces)" : "");
  if (found.wall) {
    throw models::InputError(later.where, "part '" + later.id + "' overlaps wall " + std::to_string(found.earlier + 1) +
                                              " by " + models::Readable(found.depth) + " m at its target," + simulated +
                                              ": a part cannot stand inside a wall");
  }
  const models::Part& earlier = bp.part(found.earlier);
  const std::string line = earlier.where.line > 0 ? " (line " + std::to_string(earlier.where.line) + ")" : "";
  throw models::InputError(later.where, "part '" + later.id + "' overlaps part '" + earlier.id + "'" + line + " by " +
                                            models::Readable(found.depth) + " m at their targets," + simulated +
                                            ": two parts cannot fill the same space");
}

void CheckSolidsForPhysics(const models::World& world) {
  CheckMeshesForPhysics(*world.blueprint);
  CheckSolidsApart(world);
}

double BulletScene::SweepFootprint(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double from_heading,
                                   double to_heading, double radius, double height, const Eigen::Vector3d& load_extents,
                                   Eigen::Vector3d* hit_point) const {
  const double length = (to - from).norm(), turn = to_heading - from_heading;
  constexpr double kClearance = 0.005;  // m above the floor, so the ground is not hit
  const btCollisionObject* ground = impl_->statics.front().get();
  btCylinderShapeZ body(btVector3(radius, radius, 0.5 * height));
  body.setMargin(impl_->settings.margin);
  std::optional<btBoxShape> load;
  if ((load_extents.array() > 0.0).all()) {
    load.emplace(Bt(0.5 * load_extents));
    load->setMargin(impl_->settings.margin);
  }
  const double body_z = kClearance + 0.5 * height, load_z = kClearance + height + 0.5 * load_extents.z() + 0.001;
  auto pose = [](const Eigen::Vector2d& p, double z, double heading) {
    btTransform t;
    t.setIdentity();
    t.setOrigin(btVector3(p.x(), p.y(), z));
    t.setRotation(btQuaternion(btVector3(0, 0, 1), heading));
    return t;
  };
  if (length < 1e-9) {
    // a turn in place: the body does not move; the load is tested where it
    // stands at each sample (no turn: where it stands)
    if (!load) return 1.0;
    const double corner = 0.5 * load_extents.head<2>().norm();
    const int samples = std::abs(turn) < 1e-12 ? 0 : std::max(1, static_cast<int>(std::ceil(std::abs(turn) * corner / 0.005)));
    btCollisionObject probe;
    probe.setCollisionShape(&*load);
    struct Touch : btCollisionWorld::ContactResultCallback {
      const btCollisionObject* ground;
      bool hit{false};
      btVector3 at;
      btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                               const btCollisionObjectWrapper* b, int, int) override {
        if (a->getCollisionObject() == ground || b->getCollisionObject() == ground) return 0;
        if (cp.getDistance() < 0.0 && !hit) {
          hit = true;
          at = cp.getPositionWorldOnB();
        }
        return 0;
      }
    };
    for (int k = 0; k <= samples; ++k) {
      probe.setWorldTransform(pose(from, load_z, samples == 0 ? from_heading : from_heading + turn * k / samples));
      Touch touch;
      touch.ground = ground;
      impl_->world.contactTest(&probe, touch);
      if (touch.hit) {
        if (hit_point != nullptr) *hit_point = Eg(touch.at);
        return 0.0;  // a turn in place that hits gets nowhere
      }
    }
    return 1.0;
  }
  // in pieces of at most kPiece, nearest first, up to the first piece that
  // hits: the same closest hit as one sweep, but a long drive into a dense
  // structure does not test every part along all of it
  constexpr double kPiece = 0.5;  // m
  const int pieces = std::max(1, static_cast<int>(std::ceil(length / kPiece)));
  for (int k = 0; k < pieces; ++k) {
    const double s0 = static_cast<double>(k) / pieces, s1 = static_cast<double>(k + 1) / pieces;
    const Eigen::Vector2d a2 = from + (to - from) * s0, b2 = from + (to - from) * s1;
    const double h0 = from_heading + turn * s0, h1 = from_heading + turn * s1;
    double fraction = 1.0;
    auto sweep = [&](const btConvexShape& shape, double z) {
      const btTransform a = pose(a2, z, h0), b = pose(b2, z, h1);
      SweepCallback callback(a.getOrigin(), b.getOrigin(), ground);
      impl_->world.convexSweepTest(&shape, a, b, callback, 0.0);  // pass 0 allowed penetration
      if (callback.hasHit() && callback.m_closestHitFraction < fraction) {
        fraction = callback.m_closestHitFraction;
        if (hit_point != nullptr) *hit_point = Eg(callback.m_hitPointWorld);
      }
    };
    sweep(body, body_z);
    if (load) sweep(*load, load_z);
    if (fraction < 1.0) return (k + fraction) / pieces;
  }
  return 1.0;
}

}  // namespace cobuild::engine
