// Physics::saveState/loadState: Bullet's state copied exactly (see physics.h).
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>

#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

#include "physics_impl.h"
#include "physics_regions.h"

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

// A contact point field by field: a copy of the struct would carry its
// padding, stray bytes that make two saves of one state differ.
void putVector(ByteWriter& w, const btVector3& v) {
  w.put(v.x());
  w.put(v.y());
  w.put(v.z());
}
btVector3 getVector(ByteReader& r) {
  const btScalar x = r.get<btScalar>(), y = r.get<btScalar>(), z = r.get<btScalar>();
  return {x, y, z};
}
void putPoint(ByteWriter& w, const btManifoldPoint& p) {
  for (const btVector3* v : {&p.m_localPointA, &p.m_localPointB, &p.m_positionWorldOnB, &p.m_positionWorldOnA, &p.m_normalWorldOnB,
                             &p.m_lateralFrictionDir1, &p.m_lateralFrictionDir2})
    putVector(w, *v);
  for (btScalar s : {p.m_distance1, p.m_combinedFriction, p.m_combinedRollingFriction, p.m_combinedSpinningFriction,
                     p.m_combinedRestitution, p.m_appliedImpulse, p.m_prevRHS, p.m_appliedImpulseLateral1,
                     p.m_appliedImpulseLateral2, p.m_contactMotion1, p.m_contactMotion2, p.m_contactCFM, p.m_contactERP,
                     p.m_frictionCFM})
    w.put(s);
  for (int i : {p.m_partId0, p.m_partId1, p.m_index0, p.m_index1, p.m_contactPointFlags, p.m_lifeTime}) w.put(i);
}
btManifoldPoint getPoint(ByteReader& r) {
  btManifoldPoint p;
  for (btVector3* v : {&p.m_localPointA, &p.m_localPointB, &p.m_positionWorldOnB, &p.m_positionWorldOnA, &p.m_normalWorldOnB,
                       &p.m_lateralFrictionDir1, &p.m_lateralFrictionDir2})
    *v = getVector(r);
  for (btScalar* s : {&p.m_distance1, &p.m_combinedFriction, &p.m_combinedRollingFriction, &p.m_combinedSpinningFriction,
                      &p.m_combinedRestitution, &p.m_appliedImpulse, &p.m_prevRHS, &p.m_appliedImpulseLateral1,
                      &p.m_appliedImpulseLateral2, &p.m_contactMotion1, &p.m_contactMotion2, &p.m_contactCFM, &p.m_contactERP,
                      &p.m_frictionCFM})
    *s = r.get<btScalar>();
  for (int* i : {&p.m_partId0, &p.m_partId1, &p.m_index0, &p.m_index1, &p.m_contactPointFlags, &p.m_lifeTime}) *i = r.get<int>();
  p.m_userPersistentData = nullptr;
  return p;
}

}  // namespace

std::string Physics::checkpointProblem() const {
  if (split_) return "checkpoints are for worlds in one physics region (run physics-regions=\"1\")";
  if (!impl_->sweep) return "checkpoints need the sweep-and-prune broadphase (worlds of up to 8,192 bodies, broadphase=\"sized\")";
  return "";
}

int Physics::contactPoints() const {
  if (split_) return split_->contactPoints();
  return contactPointsIn(impl_->dispatcher);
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
    for (int k = 0; k < MANIFOLD_CACHE_SIZE; ++k) putPoint(w, pm->getContactPoint(k));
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

namespace {

struct BodySaved {
  bool in = false, isStatic = false, stale = false;
  int handle = -1, activation = 0;
  btTransform t, ti, tensorAt;
  btVector3 v, w, vi, wi;
  btScalar deactivation = 0, hit = 1;
};

struct ManifoldSaved {
  int body0 = 0, body1 = 0, points = 0;
  btScalar breaking = 0, processing = 0;
  btManifoldPoint cache[MANIFOLD_CACHE_SIZE];
};

struct PairSaved {
  int h0 = 0, h1 = 0, manifold = -2;
};

bool finite(const btVector3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }
bool finite(const btTransform& t) {
  return finite(t.getOrigin()) && finite(t.getBasis()[0]) && finite(t.getBasis()[1]) && finite(t.getBasis()[2]);
}
bool finite(const btManifoldPoint& p) {
  return finite(p.m_localPointA) && finite(p.m_localPointB) && finite(p.m_positionWorldOnA) && finite(p.m_positionWorldOnB) &&
         finite(p.m_normalWorldOnB) && finite(p.m_lateralFrictionDir1) && finite(p.m_lateralFrictionDir2) &&
         std::isfinite(p.m_distance1) && std::isfinite(p.m_appliedImpulse) && std::isfinite(p.m_combinedFriction) &&
         std::isfinite(p.m_combinedRestitution) && std::isfinite(p.m_appliedImpulseLateral1) &&
         std::isfinite(p.m_appliedImpulseLateral2) && std::isfinite(p.m_contactCFM) && std::isfinite(p.m_contactERP);
}

// What a body of any world VES builds can reach (worlds are at most 4,000
// units across): beyond it a crafted state would make Bullet's arithmetic overflow.
constexpr double kFarthest = 1e6;
bool bounded(const btVector3& v) { return std::fabs(v.x()) <= kFarthest && std::fabs(v.y()) <= kFarthest && std::fabs(v.z()) <= kFarthest; }

[[noreturn]] void inconsistent(const char* what) { throw std::runtime_error(std::string("the physics state ") + what); }

}  // namespace

// Everything is read and checked first; the world is changed only once the
// state is known to be one Bullet itself could have left (a checkpoint is
// input: a damaged or crafted one must be refused, not crash the process).
void Physics::loadState(const std::string& bytes) {
  if (std::string why = checkpointProblem(); !why.empty()) throw std::runtime_error(why);
  Impl& m = *impl_;
  const std::size_t n = m.bodies.size();
  ByteReader r(bytes);
  if (r.get<std::uint32_t>() != kMagic) inconsistent("is not VES's");
  if (r.get<std::uint32_t>() != n) inconsistent("is for a world with another number of bodies");
  std::vector<BodySaved> saved(n);
  for (std::size_t i = 0; i < n; ++i) {
    BodySaved& s = saved[i];
    s.in = r.get<std::uint8_t>() != 0;
    s.isStatic = r.get<std::uint8_t>() != 0;
    s.handle = r.get<int>();
    s.t = r.get<btTransform>();
    s.ti = r.get<btTransform>();
    s.v = r.get<btVector3>();
    s.w = r.get<btVector3>();
    s.vi = r.get<btVector3>();
    s.wi = r.get<btVector3>();
    s.activation = r.get<int>();
    s.deactivation = r.get<btScalar>();
    s.hit = r.get<btScalar>();
    s.stale = r.get<std::uint8_t>() != 0;
    s.tensorAt = s.stale ? r.get<btTransform>() : s.t;
    if (s.activation < ACTIVE_TAG || s.activation > DISABLE_SIMULATION) inconsistent("has a body in an unknown activation state");
    if (!finite(s.t) || !finite(s.ti) || !finite(s.tensorAt) || !finite(s.v) || !finite(s.w) || !finite(s.vi) || !finite(s.wi) ||
        !std::isfinite(s.deactivation) || !std::isfinite(s.hit))
      inconsistent("has a body with an impossible pose or velocity");
    if (!bounded(s.t.getOrigin()) || !bounded(s.ti.getOrigin()) || !bounded(s.v) || !bounded(s.w) || !bounded(s.vi) || !bounded(s.wi))
      inconsistent("has a body beyond any world's reach or moving impossibly fast");
    // Bodies only ever become static (attached), never the other way.
    if (m.bodies[i]->isStaticObject() && !s.isStatic) inconsistent("makes a static body move");
  }
  const int count = r.get<int>();
  if (count < 0 || static_cast<std::size_t>(count) > n || !r.canHold(static_cast<std::size_t>(count), sizeof(int))) inconsistent("has an impossible world order");
  std::vector<int> order(static_cast<std::size_t>(count));
  std::vector<char> listed(n, 0);
  for (int& i : order) {
    i = r.get<int>();
    if (i < 0 || static_cast<std::size_t>(i) >= n || listed[static_cast<std::size_t>(i)] || !saved[static_cast<std::size_t>(i)].in)
      inconsistent("has an impossible world order");
    listed[static_cast<std::size_t>(i)] = 1;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (saved[i].in && !listed[i]) inconsistent("leaves a body of the world out of its order");
  CheckpointSweep::Saved sweep = m.sweep->read(r);
  // The handles the axes keep alive must be exactly the bodies in the world.
  for (std::size_t i = 0; i < n; ++i) {
    if (!saved[i].in) continue;
    const int h = saved[i].handle;
    if (!sweep.live(h) || sweep.handles[static_cast<std::size_t>(h)].body != static_cast<int>(i))
      inconsistent("does not keep the world's bodies in its broadphase");
  }
  for (const auto& x : sweep.handles)
    if (x.body < -1 || x.body >= static_cast<int>(n)) inconsistent("has a broadphase handle for a body that does not exist");
  for (std::size_t h = 1; h < sweep.handles.size(); ++h) {
    if (!sweep.live(static_cast<int>(h))) continue;
    const int body = sweep.handles[h].body;
    if (body < 0 || static_cast<std::size_t>(body) >= n || !saved[static_cast<std::size_t>(body)].in ||
        saved[static_cast<std::size_t>(body)].handle != static_cast<int>(h))
      inconsistent("has a broadphase handle for a body not in the world");
  }
  std::vector<ManifoldSaved> manifolds;
  const int manifoldCount = r.get<int>();
  // A saved manifold is at least its bodies, point count, thresholds and its
  // cache's points, seven vectors each.
  constexpr std::size_t kManifoldBytes = 3 * sizeof(int) + (2 + MANIFOLD_CACHE_SIZE * 7 * 3) * sizeof(btScalar);
  if (manifoldCount < 0 || !r.canHold(static_cast<std::size_t>(manifoldCount), kManifoldBytes)) inconsistent("has too many contacts");
  manifolds.resize(static_cast<std::size_t>(manifoldCount));
  for (ManifoldSaved& ms : manifolds) {
    ms.body0 = r.get<int>();
    ms.body1 = r.get<int>();
    ms.points = r.get<int>();
    ms.breaking = r.get<btScalar>();
    ms.processing = r.get<btScalar>();
    for (btManifoldPoint& p : ms.cache) p = getPoint(r);
    if (ms.points < 0 || ms.points > MANIFOLD_CACHE_SIZE || !std::isfinite(ms.breaking) || !std::isfinite(ms.processing))
      inconsistent("has an impossible contact");
    for (int k = 0; k < ms.points; ++k)
      if (!finite(ms.cache[k])) inconsistent("has an impossible contact");
  }
  const int pairCount = r.get<int>();
  if (pairCount < 0 || !r.canHold(static_cast<std::size_t>(pairCount), 3 * sizeof(int))) inconsistent("has too many pairs");
  std::vector<PairSaved> pairs(static_cast<std::size_t>(pairCount));
  std::vector<int> ownerOf(manifolds.size(), -1);
  std::set<std::pair<int, int>> seen;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    PairSaved& p = pairs[k];
    p.h0 = r.get<int>();
    p.h1 = r.get<int>();
    p.manifold = r.get<int>();
    if (!sweep.live(p.h0) || !sweep.live(p.h1) || p.h0 >= p.h1 || !seen.insert({p.h0, p.h1}).second)
      inconsistent("pairs bodies that cannot be paired");
    const auto& a = sweep.handles[static_cast<std::size_t>(p.h0)];
    const auto& b = sweep.handles[static_cast<std::size_t>(p.h1)];
    if (!(a.group & b.mask) || !(b.group & a.mask)) inconsistent("pairs bodies its filters keep apart");
    if (saved[static_cast<std::size_t>(a.body)].isStatic && saved[static_cast<std::size_t>(b.body)].isStatic)
      inconsistent("pairs two static bodies");
    if (p.manifold < -2 || p.manifold >= static_cast<int>(manifolds.size())) inconsistent("names a contact that does not exist");
    if (p.manifold >= 0) {
      const ManifoldSaved& ms = manifolds[static_cast<std::size_t>(p.manifold)];
      if (ownerOf[static_cast<std::size_t>(p.manifold)] >= 0 || ms.body0 != a.body || ms.body1 != b.body)
        inconsistent("has a contact that does not belong to its pair");
      ownerOf[static_cast<std::size_t>(p.manifold)] = static_cast<int>(k);
    }
  }
  for (int owner : ownerOf)
    if (owner < 0) inconsistent("has a contact no pair owns");
  if (!r.done()) inconsistent("has bytes left over");

  // Known good: now the world. Everything out: no pair, algorithm or manifold survives.
  for (std::size_t i = 0; i < n; ++i)
    if (m.inWorld[i]) m.world.removeRigidBody(m.bodies[i].get());
  m.staleTensors.clear();
  for (std::size_t i = 0; i < n; ++i) {
    btRigidBody& b = *m.bodies[i];
    const BodySaved& s = saved[i];
    if (s.isStatic && !b.isStaticObject()) {  // attached since the start
      b.setMassProps(0, btVector3(0, 0, 0));
      b.setCollisionFlags(b.getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
    }
    // The inertia tensor as Bullet last computed it, then the pose.
    b.setWorldTransform(s.tensorAt);
    b.updateInertiaTensor();
    b.setWorldTransform(s.t);
    b.setInterpolationWorldTransform(s.ti);
    b.setLinearVelocity(s.v);
    b.setAngularVelocity(s.w);
    b.setInterpolationLinearVelocity(s.vi);
    b.setInterpolationAngularVelocity(s.wi);
    b.forceActivationState(s.activation);
    b.setDeactivationTime(s.deactivation);
    b.setHitFraction(s.hit);
    m.tensorFrom[i].reset();
    if (s.stale) {
      m.tensorFrom[i] = s.tensorAt;
      m.staleTensors.push_back(static_cast<int>(i));
    }
    m.inWorld[i] = s.in;
  }
  // Back in, in the saved world order; filters as each body is now.
  for (int i : order) {
    btRigidBody* b = m.bodies[static_cast<std::size_t>(i)].get();
    const int activation = b->getActivationState();
    if (b->getCollisionShape()->getShapeType() == STATIC_PLANE_PROXYTYPE) m.world.addRigidBody(b, kGroupGround, 0);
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
  m.sweep->apply(sweep, [&](int body) -> void* { return m.bodies[static_cast<std::size_t>(body)].get(); });
  for (std::size_t i = 0; i < n; ++i) m.bodies[i]->setBroadphaseHandle(saved[i].in ? m.sweep->handle(saved[i].handle) : nullptr);
  for (const PairSaved& p : pairs)
    if (!cache->addOverlappingPair(m.sweep->handle(p.h0), m.sweep->handle(p.h1)))
      inconsistent("has a pair the filters refuse");  // cannot happen: the filters were checked
  // Looked up once all are in: adding a pair may grow the cache's table and
  // move every pair before it (ASan caught the dangling pointers).
  std::vector<btBroadphasePair*> made(pairs.size(), nullptr);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    made[k] = cache->findPair(m.sweep->handle(pairs[k].h0), m.sweep->handle(pairs[k].h1));
    if (!made[k]) inconsistent("has a pair the broadphase lost");
  }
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
    const int before = m.dispatcher.getNumManifolds();
    p.m_algorithm = m.dispatcher.findAlgorithm(&w0, &w1, nullptr, BT_CONTACT_POINT_ALGORITHMS);
    // A convex-convex algorithm (round bodies) makes its manifold at its
    // first collision, not as it is constructed: one collision makes it, in
    // its place in the dispatcher's order (its points are overwritten below).
    if (wantManifold && p.m_algorithm && m.dispatcher.getNumManifolds() == before) {
      btManifoldResult result(&w0, &w1);
      p.m_algorithm->processCollision(&w0, &w1, m.world.getDispatchInfo(), &result);
    }
    o0->forceActivationState(a0);
    o1->forceActivationState(a1);
  };
  for (std::size_t k = 0; k < manifolds.size(); ++k) makeAlgorithm(*made[static_cast<std::size_t>(ownerOf[k])], true);
  for (std::size_t k = 0; k < pairs.size(); ++k)
    if (pairs[k].manifold == -1) makeAlgorithm(*made[k], false);
  for (std::size_t k = 0; k < manifolds.size() && static_cast<int>(k) < m.dispatcher.getNumManifolds(); ++k) {
    btPersistentManifold* pm = m.dispatcher.getManifoldByIndexInternal(static_cast<int>(k));
    const ManifoldSaved& ms = manifolds[k];
    pm->setContactBreakingThreshold(ms.breaking);
    pm->setContactProcessingThreshold(ms.processing);
    pm->setNumContacts(ms.points);
    for (int c = 0; c < MANIFOLD_CACHE_SIZE; ++c) pm->getContactPoint(c) = ms.cache[c];
  }
}

}  // namespace ves::core
