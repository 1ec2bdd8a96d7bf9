#pragma once
// Physics's insides, shared by physics.cpp (the world) and
// physics_checkpoint.cpp (its exact state). Bullet headers stay in core/src.
#include <btBulletDynamicsCommon.h>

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
enum : int { kGroupGround = 1 << 6, kGroupBox = 1 << 7, kGroupStatic = 1 << 8 };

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
  // clientOf(body index) gives the object a handle belongs to.
  void load(ByteReader& r, const std::function<void*(int)>& clientOf) {
    const auto n = r.get<unsigned short>(), free = r.get<unsigned short>(), max = r.get<unsigned short>();
    if (max != m_maxHandles) throw std::runtime_error("the physics state is for a world of another size");
    m_numHandles = n;
    m_firstFreeHandle = free;
    for (unsigned h = 0; h < m_maxHandles; ++h) {
      Handle& x = m_pHandles[h];
      r.getBytes(x.m_minEdges, sizeof x.m_minEdges);
      r.getBytes(x.m_maxEdges, sizeof x.m_maxEdges);
      x.m_collisionFilterGroup = r.get<int>();
      x.m_collisionFilterMask = r.get<int>();
      x.m_uniqueId = r.get<int>();
      x.m_aabbMin = r.get<btVector3>();
      x.m_aabbMax = r.get<btVector3>();
      const int body = r.get<int>();
      x.m_clientObject = body >= 0 ? clientOf(body) : nullptr;
      x.m_dbvtProxy = nullptr;
    }
    for (int axis = 0; axis < 3; ++axis) r.getBytes(m_pEdges[axis], sizeof(Edge) * (m_maxHandles * 2u));
    validate();
  }
  // A checkpoint is input: its axes must be what Bullet itself could have
  // left (sorted edges naming live handles that name them back, a free list
  // that ends), or stepping would read out of bounds.
  void validate() const {
    auto fail = [] { throw std::runtime_error("the physics state's broadphase is inconsistent"); };
    const unsigned edges = 2u * m_numHandles + 2u;
    if (m_numHandles >= m_maxHandles || edges > 2u * m_maxHandles) fail();
    std::vector<char> live(m_maxHandles, 0);
    for (int axis = 0; axis < 3; ++axis) {
      const Edge* e = m_pEdges[axis];
      if (e[0].m_handle != 0 || e[edges - 1].m_handle != 0) fail();
      for (unsigned i = 1; i < edges; ++i) {
        if (e[i].m_pos < e[i - 1].m_pos) fail();
        if (i + 1 < edges) {
          const unsigned h = e[i].m_handle;
          if (h == 0 || h >= m_maxHandles) fail();
          const Handle& x = m_pHandles[h];
          const bool isMax = e[i].IsMax() != 0;
          if ((isMax ? x.m_maxEdges[axis] : x.m_minEdges[axis]) != i) fail();
          live[h] = 1;
        }
      }
    }
    std::size_t count = 0;
    for (unsigned h = 1; h < m_maxHandles; ++h) count += live[h];
    if (count != m_numHandles) fail();
    for (unsigned h = 1; h < m_maxHandles; ++h)
      if (live[h] && !m_pHandles[h].m_clientObject) fail();
    unsigned steps = 0;
    for (unsigned f = m_firstFreeHandle; f != 0; f = m_pHandles[f].GetNextFree()) {
      if (f >= m_maxHandles || live[f] || ++steps > m_maxHandles) fail();
    }
  }
  bool live(int index) const {
    return index > 0 && index < int(m_maxHandles) && m_pHandles[index].m_clientObject != nullptr;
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
