// Physics::saveState/loadState: Bullet's state copied exactly (see physics.h).
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>

#include <map>
#include <stdexcept>
#include <string>

#include "physics_impl.h"

namespace ves::core {
namespace {

constexpr std::uint32_t kMagic = 0x56455331;  // "VES1"

int bodyIndex(const btCollisionObject* o) { return o->getUserIndex(); }

void putBody(ByteWriter& w, const btRigidBody& b) {
  w.put(b.getWorldTransform());
  w.put(b.getInterpolationWorldTransform());
  w.put(b.getLinearVelocity());
  w.put(b.getAngularVelocity());
  w.put(b.getInterpolationLinearVelocity());
  w.put(b.getInterpolationAngularVelocity());
  w.put(b.getActivationState());
  w.put(b.getDeactivationTime());
  w.put(b.getHitFraction());
}

}  // namespace

std::string Physics::checkpointProblem() const {
  if (!impl_->sweep) return "checkpoints need the sweep-and-prune broadphase (worlds of up to 8,192 bodies, broadphase=\"sized\")";
  for (const BoxBody& s : impl_->specs)
    if (s.round) return "checkpoints are for worlds of boxes; this one has round bodies";
  return "";
}

int Physics::contactPoints() const {
  int n = 0;
  for (int i = 0; i < impl_->dispatcher.getNumManifolds(); ++i) n += impl_->dispatcher.getManifoldByIndexInternal(i)->getNumContacts();
  return n;
}

std::string Physics::saveState() const {
  if (std::string why = checkpointProblem(); !why.empty()) throw std::runtime_error(why);
  ByteWriter w;
  Impl& m = *impl_;
  w.put(kMagic);
  w.put(static_cast<std::uint32_t>(m.bodies.size()));
  for (std::size_t i = 0; i < m.bodies.size(); ++i) {
    const btRigidBody& b = *m.bodies[i];
    w.put(static_cast<std::uint8_t>(m.inWorld[i]));
    w.put(static_cast<std::uint8_t>(b.isStaticObject()));
    w.put(b.getBroadphaseHandle() ? b.getBroadphaseHandle()->getUid() : -1);
    putBody(w, b);
    w.put(static_cast<std::uint8_t>(m.tensorFrom[i].has_value()));
    if (m.tensorFrom[i]) w.put(*m.tensorFrom[i]);
  }
  // The world's object order (islands are numbered in it).
  const btCollisionObjectArray& objects = m.world.getCollisionObjectArray();
  w.put(objects.size());
  for (int i = 0; i < objects.size(); ++i) w.put(bodyIndex(objects[i]));
  m.sweep->save(w, [](const btBroadphaseProxy* p) { return bodyIndex(static_cast<const btCollisionObject*>(p->m_clientObject)); });
  // Manifolds in the dispatcher's order, then pairs in the cache's order with
  // whether each has an algorithm and which manifold it owns.
  std::map<const btPersistentManifold*, int> manifoldIndex;
  w.put(m.dispatcher.getNumManifolds());
  for (int i = 0; i < m.dispatcher.getNumManifolds(); ++i) {
    const btPersistentManifold* pm = m.dispatcher.getManifoldByIndexInternal(i);
    manifoldIndex[pm] = i;
    w.put(bodyIndex(pm->getBody0()));
    w.put(bodyIndex(pm->getBody1()));
    w.put(pm->getNumContacts());
    w.put(pm->getContactBreakingThreshold());
    w.put(pm->getContactProcessingThreshold());
    for (int k = 0; k < MANIFOLD_CACHE_SIZE; ++k) {
      btManifoldPoint p = pm->getContactPoint(k);
      p.m_userPersistentData = nullptr;
      w.putBytes(&p, sizeof p);
    }
  }
  const btBroadphasePairArray& pairs = m.broadphase->getOverlappingPairCache()->getOverlappingPairArray();
  w.put(pairs.size());
  btManifoldArray owned;
  for (int i = 0; i < pairs.size(); ++i) {
    const btBroadphasePair& p = pairs[i];
    w.put(p.m_pProxy0->getUid());
    w.put(p.m_pProxy1->getUid());
    int manifold = -2;  // -2: no algorithm; -1: an algorithm without a manifold
    if (p.m_algorithm) {
      owned.resize(0);
      p.m_algorithm->getAllContactManifolds(owned);
      manifold = owned.size() ? manifoldIndex.at(owned[0]) : -1;
    }
    w.put(manifold);
  }
  return std::move(w.bytes());
}

void Physics::loadState(const std::string& bytes) {
  if (std::string why = checkpointProblem(); !why.empty()) throw std::runtime_error(why);
  Impl& m = *impl_;
  ByteReader r(bytes);
  if (r.get<std::uint32_t>() != kMagic) throw std::runtime_error("not a VES physics state");
  if (r.get<std::uint32_t>() != m.bodies.size()) throw std::runtime_error("the physics state is for a world with another number of bodies");
  // Everything out: no pair, algorithm or manifold survives.
  for (std::size_t i = 0; i < m.bodies.size(); ++i)
    if (m.inWorld[i]) m.world.removeRigidBody(m.bodies[i].get());
  struct Saved {
    bool in = false, isStatic = false;
    int handle = -1;
  };
  std::vector<Saved> saved(m.bodies.size());
  m.staleTensors.clear();
  for (std::size_t i = 0; i < m.bodies.size(); ++i) {
    btRigidBody& b = *m.bodies[i];
    Saved& s = saved[i];
    s.in = r.get<std::uint8_t>() != 0;
    s.isStatic = r.get<std::uint8_t>() != 0;
    s.handle = r.get<int>();
    if (s.isStatic && !b.isStaticObject()) {  // attached since the start
      b.setMassProps(0, btVector3(0, 0, 0));
      b.setCollisionFlags(b.getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
    }
    const btTransform t = r.get<btTransform>(), ti = r.get<btTransform>();
    const btVector3 v = r.get<btVector3>(), w = r.get<btVector3>(), vi = r.get<btVector3>(), wi = r.get<btVector3>();
    const int activation = r.get<int>();
    if (activation < ACTIVE_TAG || activation > DISABLE_SIMULATION) throw std::runtime_error("the physics state has a body in an unknown activation state");
    const btScalar deactivation = r.get<btScalar>(), hit = r.get<btScalar>();
    const bool stale = r.get<std::uint8_t>() != 0;
    const btTransform tensorAt = stale ? r.get<btTransform>() : t;
    // The inertia tensor as Bullet last computed it, then the pose.
    b.setWorldTransform(tensorAt);
    b.updateInertiaTensor();
    b.setWorldTransform(t);
    b.setInterpolationWorldTransform(ti);
    b.setLinearVelocity(v);
    b.setAngularVelocity(w);
    b.setInterpolationLinearVelocity(vi);
    b.setInterpolationAngularVelocity(wi);
    b.forceActivationState(activation);
    b.setDeactivationTime(deactivation);
    b.setHitFraction(hit);
    m.tensorFrom[i].reset();
    if (stale) {
      m.tensorFrom[i] = tensorAt;
      m.staleTensors.push_back(static_cast<int>(i));
    }
    m.inWorld[i] = s.in;
  }
  // Back in, in the saved world order; filters as each body is now.
  const int count = r.get<int>();
  for (int k = 0; k < count; ++k) {
    const int i = r.get<int>();
    if (i < 0 || static_cast<std::size_t>(i) >= m.bodies.size()) throw std::runtime_error("the physics state names a body that does not exist");
    btRigidBody* b = m.bodies[static_cast<std::size_t>(i)].get();
    const bool ground = b->getCollisionShape()->getShapeType() == STATIC_PLANE_PROXYTYPE;
    const int activation = b->getActivationState();
    if (ground) m.world.addRigidBody(b, kGroupGround, 0);
    else if (b->isStaticObject()) m.world.addRigidBody(b, kGroupStatic, kGroupBox);
    else m.world.addRigidBody(b, kGroupBox, kGroupBox | kGroupStatic);
    b->forceActivationState(activation);  // adding may have changed it
  }
  btOverlappingPairCache* cache = m.broadphase->getOverlappingPairCache();
  // The pairs adding made, out (with their algorithms and manifolds).
  while (cache->getNumOverlappingPairs() > 0) {
    btBroadphasePair& p = cache->getOverlappingPairArray()[cache->getNumOverlappingPairs() - 1];
    cache->removeOverlappingPair(p.m_pProxy0, p.m_pProxy1, &m.dispatcher);
  }
  m.sweep->load(r, [&](int body) -> void* {
    if (body < 0 || static_cast<std::size_t>(body) >= m.bodies.size()) throw std::runtime_error("the physics state names a body that does not exist");
    return m.bodies[static_cast<std::size_t>(body)].get();
  });
  for (std::size_t i = 0; i < m.bodies.size(); ++i) {
    if (saved[i].in && (!m.sweep->live(saved[i].handle) || m.sweep->handle(saved[i].handle)->m_clientObject != m.bodies[i].get()))
      throw std::runtime_error("the physics state's broadphase does not hold the bodies it says are in the world");
    m.bodies[i]->setBroadphaseHandle(saved[i].in ? m.sweep->handle(saved[i].handle) : nullptr);
  }
  struct ManifoldSaved {
    int body0, body1, points;
    btScalar breaking, processing;
    btManifoldPoint cache[MANIFOLD_CACHE_SIZE];
  };
  std::vector<ManifoldSaved> manifolds(static_cast<std::size_t>(r.get<int>()));
  for (ManifoldSaved& ms : manifolds) {
    ms.body0 = r.get<int>();
    ms.body1 = r.get<int>();
    ms.points = r.get<int>();
    ms.breaking = r.get<btScalar>();
    ms.processing = r.get<btScalar>();
    for (btManifoldPoint& p : ms.cache) r.getBytes(&p, sizeof p);
  }
  const int pairCount = r.get<int>();
  std::vector<std::pair<btBroadphasePair*, int>> withAlgorithm;
  std::vector<int> pairOfManifold(manifolds.size(), -1);
  for (int k = 0; k < pairCount; ++k) {
    const int h0 = r.get<int>(), h1 = r.get<int>(), manifold = r.get<int>();
    if (!m.sweep->live(h0) || !m.sweep->live(h1) || h0 == h1) throw std::runtime_error("the physics state pairs a body that is not in the world");
    btBroadphasePair* p = cache->addOverlappingPair(m.sweep->handle(h0), m.sweep->handle(h1));
    if (!p) throw std::runtime_error("the physics state has a pair the filters refuse");
    if (manifold >= 0) {
      if (static_cast<std::size_t>(manifold) >= manifolds.size()) throw std::runtime_error("the physics state names a manifold that does not exist");
      pairOfManifold[static_cast<std::size_t>(manifold)] = static_cast<int>(withAlgorithm.size());
    }
    if (manifold != -2) withAlgorithm.emplace_back(p, manifold);
  }
  if (!r.done()) throw std::runtime_error("the physics state has bytes left over");
  // Algorithms: first those owning manifolds, in the manifolds' order (each
  // makes its manifold as it is constructed, so the dispatcher's array comes
  // out in the saved order), then those without.
  auto makeAlgorithm = [&](btBroadphasePair& p, bool wantManifold) {
    auto* o0 = static_cast<btCollisionObject*>(p.m_pProxy0->m_clientObject);
    auto* o1 = static_cast<btCollisionObject*>(p.m_pProxy1->m_clientObject);
    const int a0 = o0->getActivationState(), a1 = o1->getActivationState();
    // needsCollision decides whether the algorithm makes a manifold.
    o0->forceActivationState(wantManifold ? ACTIVE_TAG : ISLAND_SLEEPING);
    o1->forceActivationState(wantManifold ? ACTIVE_TAG : ISLAND_SLEEPING);
    btCollisionObjectWrapper w0(nullptr, o0->getCollisionShape(), o0, o0->getWorldTransform(), -1, -1);
    btCollisionObjectWrapper w1(nullptr, o1->getCollisionShape(), o1, o1->getWorldTransform(), -1, -1);
    p.m_algorithm = m.dispatcher.findAlgorithm(&w0, &w1, nullptr, BT_CONTACT_POINT_ALGORITHMS);
    o0->forceActivationState(a0);
    o1->forceActivationState(a1);
  };
  for (std::size_t k = 0; k < manifolds.size(); ++k) {
    if (pairOfManifold[k] < 0) throw std::runtime_error("the physics state has a manifold no pair owns");
    makeAlgorithm(*withAlgorithm[static_cast<std::size_t>(pairOfManifold[k])].first, true);
  }
  for (auto& [p, manifold] : withAlgorithm)
    if (manifold == -1) makeAlgorithm(*p, false);
  if (m.dispatcher.getNumManifolds() != static_cast<int>(manifolds.size()))
    throw std::runtime_error("the restored contacts do not match the saved ones");
  for (std::size_t k = 0; k < manifolds.size(); ++k) {
    btPersistentManifold* pm = m.dispatcher.getManifoldByIndexInternal(static_cast<int>(k));
    const ManifoldSaved& ms = manifolds[k];
    if (bodyIndex(pm->getBody0()) != ms.body0 || bodyIndex(pm->getBody1()) != ms.body1)
      throw std::runtime_error("the restored contacts do not match the saved ones");
    pm->setContactBreakingThreshold(ms.breaking);
    pm->setContactProcessingThreshold(ms.processing);
    pm->setNumContacts(ms.points);
    for (int c = 0; c < MANIFOLD_CACHE_SIZE; ++c) pm->getContactPoint(c) = ms.cache[c];
  }
}

}  // namespace ves::core
