#pragma once
// Physics's insides, shared by physics.cpp (the world) and
// physics_checkpoint.cpp (its exact state). Bullet headers stay in core/src.
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <functional>
#include <stdexcept>
#include <memory>
#include <optional>
#include <vector>

#include "physics_state.h"
#include "ves/core/physics.h"

namespace ves::core {

// Collision groups. Motion is planar (z locked by the linear factor), so floor
// contacts would carry no information and cost a manifold per box; the floor is
// a static body that boxes do not collide with, and floor friction acts as
// linear damping on the boxes instead.
// kGroupCopy: a moving body's kinematic copy in a neighbouring physics region
// (physics_regions.h); it meets moving bodies only.
enum : int { kGroupGround = 1 << 6, kGroupBox = 1 << 7, kGroupStatic = 1 << 8, kGroupCopy = 1 << 9 };

inline btTransform transformOf(double x, double y, double z, double yaw) {
  btTransform t;
  t.setIdentity();
  t.setOrigin(btVector3(btScalar(x), btScalar(y), btScalar(z)));
  t.setRotation(btQuaternion(btVector3(0, 0, 1), btScalar(yaw)));
  return t;
}

// What one Bullet world and a region's world do alike to a body, a world or
// a dispatcher.
inline void setPlanarVelocity(btRigidBody& b, double vx, double vy) {
  b.setLinearVelocity(btVector3(btScalar(vx), btScalar(vy), 0));
  if (vx != 0 || vy != 0) b.activate(true);
}
inline void setPlanarSpin(btRigidBody& b, double w) {
  b.setAngularVelocity(btVector3(0, 0, btScalar(w)));
  if (w != 0) b.activate(true);
}
inline Pose planarPose(const btRigidBody& b) {
  const btTransform& t = b.getWorldTransform();
  const btMatrix3x3& m = t.getBasis();
  return {t.getOrigin().x(), t.getOrigin().y(), std::atan2(double(m[1][0]), double(m[0][0]))};
}
// Made static where it is put (not yet in a world).
inline void makeStaticAt(btRigidBody& b, const btTransform& t) {
  b.setMassProps(0, btVector3(0, 0, 0));
  b.setCollisionFlags(b.getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
  b.setLinearVelocity(btVector3(0, 0, 0));
  b.setAngularVelocity(btVector3(0, 0, 0));
  b.setWorldTransform(t);
  b.updateInertiaTensor();
}
inline void configurePlanarWorld(btDiscreteDynamicsWorld& w, int solverIterations) {
  w.setGravity(btVector3(0, 0, 0));
  // Static bodies never move; Bullet would otherwise refresh their bounds every step.
  w.setForceUpdateAllAabbs(false);
  w.getSolverInfo().m_numIterations = solverIterations;
}
inline int contactPointsIn(const btCollisionDispatcher& d) {
  int n = 0;
  for (int i = 0; i < d.getNumManifolds(); ++i) n += d.getManifoldByIndexInternal(i)->getNumContacts();
  return n;
}
// Bullet's closest hit among moving and static bodies: the body's user index
// and the fraction of the ray, or nothing.
inline std::optional<std::pair<int, double>> closestHit(const btCollisionWorld& w, const btVector3& from, const btVector3& to) {
  btCollisionWorld::ClosestRayResultCallback cb(from, to);
  cb.m_collisionFilterGroup = kGroupBox;
  cb.m_collisionFilterMask = kGroupBox | kGroupStatic;  // not the copies of moving bodies
  w.rayTest(from, to, cb);
  if (!cb.hasHit()) return std::nullopt;
  return std::make_pair(cb.m_collisionObject->getUserIndex(), double(cb.m_closestHitFraction));
}

// A body's shape as VES gives it to Bullet.
std::unique_ptr<btConvexInternalShape> makeShape(const BoxBody& spec);
// A body of that shape at the spec's pose, mass `mass` (0: static or
// kinematic); planar motion set up for moving ones.
std::unique_ptr<btRigidBody> makeBody(const BoxBody& spec, btCollisionShape* shape, double mass);

// Sweep and prune whose sorted axes and handles a checkpoint can copy: their
// order (ties included) decides when pairs appear, so a restored world must
// have the very same arrays, not merely the same boxes.
class CheckpointSweep : public btAxisSweep3 {
 public:
  using btAxisSweep3::btAxisSweep3;
  void save(ByteWriter& w, const std::function<int(const btBroadphaseProxy*)>& bodyOf) const {
    w.put(m_numHandles);
    w.put(m_firstFreeHandle);
    w.put(m_maxHandles);
    for (unsigned h = 0; h < m_maxHandles; ++h) {
      const Handle& x = m_pHandles[h];
      w.putBytes(x.m_minEdges, sizeof x.m_minEdges);
      w.putBytes(x.m_maxEdges, sizeof x.m_maxEdges);
      w.put(x.m_collisionFilterGroup);
      w.put(x.m_collisionFilterMask);
      w.put(x.m_uniqueId);
      w.put(x.m_aabbMin);
      w.put(x.m_aabbMax);
      w.put(x.m_clientObject ? bodyOf(&x) : -1);
    }
    for (int axis = 0; axis < 3; ++axis) w.putBytes(m_pEdges[axis], sizeof(Edge) * (m_maxHandles * 2u));
  }
  // A saved sweep read and checked, not yet applied.
  struct Saved {
    struct HandleSaved {
      unsigned short minEdges[3], maxEdges[3];
      int group = 0, mask = 0, uid = 0, body = -1;
      btVector3 aabbMin, aabbMax;
    };
    unsigned short numHandles = 0, firstFree = 0;
    std::vector<HandleSaved> handles;
    std::vector<Edge> edges[3];
    std::vector<char> isLive;
    bool live(int h) const { return h > 0 && h < int(isLive.size()) && isLive[static_cast<std::size_t>(h)]; }
  };
  // A checkpoint is input: its axes must be what Bullet itself could have
  // left (sorted edges naming live handles that name them back, a free list
  // that ends), or stepping would read out of bounds.
  Saved read(ByteReader& r) const {
    auto fail = [] { throw std::runtime_error("the physics state's broadphase is inconsistent"); };
    Saved s;
    s.numHandles = r.get<unsigned short>();
    s.firstFree = r.get<unsigned short>();
    if (r.get<unsigned short>() != m_maxHandles) throw std::runtime_error("the physics state is for a world of another size");
    s.handles.resize(m_maxHandles);
    for (auto& x : s.handles) {
      r.getBytes(x.minEdges, sizeof x.minEdges);
      r.getBytes(x.maxEdges, sizeof x.maxEdges);
      x.group = r.get<int>();
      x.mask = r.get<int>();
      x.uid = r.get<int>();
      x.aabbMin = r.get<btVector3>();
      x.aabbMax = r.get<btVector3>();
      x.body = r.get<int>();
    }
    for (auto& e : s.edges) {
      e.resize(m_maxHandles * 2u);
      r.getBytes(e.data(), sizeof(Edge) * e.size());
    }
    const unsigned edges = 2u * s.numHandles + 2u;
    if (s.numHandles >= m_maxHandles || edges > 2u * m_maxHandles) fail();
    s.isLive.assign(m_maxHandles, 0);
    for (int axis = 0; axis < 3; ++axis) {
      const std::vector<Edge>& e = s.edges[axis];
      if (e[0].m_handle != 0 || e[edges - 1].m_handle != 0) fail();
      for (unsigned i = 1; i < edges; ++i) {
        if (e[i].m_pos < e[i - 1].m_pos) fail();
        if (i + 1 == edges) break;
        const unsigned h = e[i].m_handle;
        if (h == 0 || h >= m_maxHandles) fail();
        const auto& x = s.handles[h];
        if ((e[i].IsMax() ? x.maxEdges[axis] : x.minEdges[axis]) != i) fail();
        s.isLive[h] = 1;
      }
    }
    std::size_t count = 0;
    for (unsigned h = 1; h < m_maxHandles; ++h) {
      if (!s.isLive[h]) continue;
      ++count;
      if (s.handles[h].uid != int(h)) fail();
      for (int axis = 0; axis < 3; ++axis)
        if (s.handles[h].minEdges[axis] == 0 || s.handles[h].maxEdges[axis] >= edges - 1 ||
            s.handles[h].minEdges[axis] >= s.handles[h].maxEdges[axis])
          fail();
    }
    if (count != s.numHandles) fail();
    unsigned steps = 0;
    for (unsigned f = s.firstFree; f != 0; f = s.handles[f].minEdges[0]) {  // the free list runs through minEdges[0]
      if (f >= m_maxHandles || s.isLive[f] || ++steps > m_maxHandles) fail();
    }
    return s;
  }
  // clientOf(body index) gives the object a handle names (bodies checked by the caller).
  void apply(const Saved& s, const std::function<void*(int)>& clientOf) {
    m_numHandles = s.numHandles;
    m_firstFreeHandle = s.firstFree;
    for (unsigned h = 0; h < m_maxHandles; ++h) {
      Handle& x = m_pHandles[h];
      const auto& y = s.handles[h];
      std::copy(std::begin(y.minEdges), std::end(y.minEdges), x.m_minEdges);
      std::copy(std::begin(y.maxEdges), std::end(y.maxEdges), x.m_maxEdges);
      x.m_collisionFilterGroup = y.group;
      x.m_collisionFilterMask = y.mask;
      x.m_uniqueId = y.uid;
      x.m_aabbMin = y.aabbMin;
      x.m_aabbMax = y.aabbMax;
      // Free handles keep the body they last held, as Bullet leaves them.
      x.m_clientObject = y.body >= 0 ? clientOf(y.body) : nullptr;
      x.m_dbvtProxy = nullptr;
    }
    for (int axis = 0; axis < 3; ++axis) std::copy(s.edges[axis].begin(), s.edges[axis].end(), m_pEdges[axis]);
  }
  btBroadphaseProxy* handle(int index) {
    if (index < 0 || index >= int(m_maxHandles)) throw std::runtime_error("the physics state names a broadphase handle that does not exist");
    return &m_pHandles[index];
  }
};

struct Physics::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  // Sweep and prune for worlds up to 8,192 bodies: motion is coherent
  // (agents move a fraction of a foot a frame), so its sorted axes change
  // little each step, where the dynamic tree rebuilt its leaves for every
  // moving box every frame. Beyond, Bullet's dynamic AABB tree (its default).
  // No ray accelerator: VES casts its rays on its own grid (Bullet rayTest still
  // works, by testing every object, for the tests that compare with it).
  std::unique_ptr<btBroadphaseInterface> broadphase;
  CheckpointSweep* sweep = nullptr;  // the broadphase when it is sweep and prune
  btSequentialImpulseConstraintSolver solver;
  std::unique_ptr<btDiscreteDynamicsWorld> worldPtr;
  btDiscreteDynamicsWorld& world;

  Impl(std::size_t capacity, Broadphase kind)
      : broadphase(kind == Broadphase::dynamicTree ? std::make_unique<btDbvtBroadphase>() : makeBroadphase(capacity)),
        worldPtr(std::make_unique<btDiscreteDynamicsWorld>(&dispatcher, broadphase.get(), &solver, &config)),
        world(*worldPtr) {
    sweep = dynamic_cast<CheckpointSweep*>(broadphase.get());
  }
  ~Impl() { worldPtr.reset(); }

  static std::unique_ptr<btBroadphaseInterface> makeBroadphase(std::size_t capacity) {
    const btVector3 lo(-4096, -4096, -64), hi(4096, 4096, 64);
    // Measured (diffusion world, 1 thread): at 1,205 bodies sweep and prune
    // ran 570 frames/s to the tree's 458; at 12,005 bodies the tree was ahead
    // (23 to 21 frames/s) and built the world in a fraction of the time
    // (inserting into sorted axes is linear per body).
    constexpr std::size_t kShortHandles = 8192;
    const std::size_t handles = std::max<std::size_t>(capacity, 1024);
    if (handles <= kShortHandles)
      return std::make_unique<CheckpointSweep>(lo, hi, static_cast<unsigned short>(handles), nullptr, true);
    return std::make_unique<btDbvtBroadphase>();
  }
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::vector<bool> inWorld;
  std::vector<BoxBody> specs;
  // A body teleported by setPose keeps the inertia tensor of where it was until
  // Bullet next integrates it; a checkpoint must give it back that tensor.
  std::vector<std::optional<btTransform>> tensorFrom;
  std::vector<int> staleTensors;
  std::vector<int> groups, masks;  // collision filter of each body as added
};

}  // namespace ves::core
