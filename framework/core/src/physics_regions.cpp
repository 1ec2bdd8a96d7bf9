#include "physics_regions.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "physics_impl.h"

namespace ves::core {

struct RegionPhysics::Region {
  explicit Region(std::unique_ptr<btBroadphaseInterface> b) : broadphase(std::move(b)) {}
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  std::unique_ptr<btBroadphaseInterface> broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, broadphase.get(), &solver, &config};
  double lo = 0, hi = 0;
  // Bodies (and copies) to take out and put in before the next step, in
  // the order found; see step().
  struct Coming {
    btRigidBody* body;
    int group, mask;
  };
  std::vector<btRigidBody*> leaving;
  std::vector<Coming> coming;
};

struct RegionPhysics::Body {
  BoxBody spec;
  std::unique_ptr<btCollisionShape> shape;  // shared by the body and its copies
  std::unique_ptr<btRigidBody> rigid;
  int home = -1;  // the strip holding `rigid`; -1: out of physics
  bool isStatic = false;
  double halfDiagonal = 0;
  struct Copy {
    int region;
    std::unique_ptr<btRigidBody> body;
  };
  std::vector<Copy> copies;  // in the order they were made
};

namespace {
// The x range a body covers, from its pose and half-diagonal (a bound that
// needs no Bullet call and holds at any yaw).
void xRange(const btRigidBody& b, double halfDiagonal, double& x0, double& x1) {
  const double x = b.getWorldTransform().getOrigin().x();
  x0 = x - halfDiagonal;
  x1 = x + halfDiagonal;
}
}  // namespace

// Sweep and prune, as for one world: motion is coherent, and measured on
// swarm-10k (8 strips of some 2,500 bodies) it stepped in 29 % less time than
// the dynamic tree. A strip holds at most every body and one copy of each,
// which sizes its handles; its axes span the strips' area with room around.
static std::unique_ptr<btBroadphaseInterface> sweep(const PhysicsRegions& r, std::size_t capacity, Broadphase kind) {
  if (kind == Broadphase::dynamicTree) return std::make_unique<btDbvtBroadphase>();
  const double pad = 0.1 * std::max(r.maxX - r.minX, r.maxY - r.minY) + 64;
  const btVector3 lo(btScalar(r.minX - pad), btScalar(r.minY - pad), -64), hi(btScalar(r.maxX + pad), btScalar(r.maxY + pad), 64);
  const std::size_t handles = 2 * capacity + 2;
  if (handles < 32000) return std::make_unique<btAxisSweep3>(lo, hi, static_cast<unsigned short>(handles), nullptr, true);
  return std::make_unique<bt32BitAxisSweep3>(lo, hi, static_cast<unsigned>(handles), nullptr, true);
}

RegionPhysics::RegionPhysics(double timestep, const PhysicsRegions& r, std::size_t capacity, Broadphase kind,
                             int solverIterations)
    : timestep_(timestep), minX_(r.minX), width_((r.maxX - r.minX) / r.count) {
  if (r.count < 2 || r.count > PhysicsRegions::kMax || !(r.maxX > r.minX) || !(r.maxY > r.minY))
    throw std::invalid_argument("physics regions: 2 to 64 strips over an area");
  for (int i = 0; i < r.count; ++i) {
    auto g = std::make_unique<Region>(sweep(r, capacity, kind));
    g->lo = minX_ + i * width_;
    g->hi = i + 1 == r.count ? r.maxX : minX_ + (i + 1) * width_;
    configurePlanarWorld(g->world, solverIterations);
    regions_.push_back(std::move(g));
  }
}

RegionPhysics::~RegionPhysics() {
  for (auto& b : bodies_)
    if (b) unplace(*b);
}

int RegionPhysics::count() const { return static_cast<int>(regions_.size()); }
std::size_t RegionPhysics::bodies() const { return bodies_.size(); }

int RegionPhysics::regionOf(double x) const {
  // Bodies beyond the strips' range belong to the outermost strip.
  const int i = static_cast<int>(std::floor((x - minX_) / width_));
  return std::clamp(i, 0, count() - 1);
}

int RegionPhysics::addPlaceholder() {
  bodies_.push_back(nullptr);
  rigid_.push_back(nullptr);
  placed_.push_back(0);
  return static_cast<int>(bodies_.size() - 1);
}

int RegionPhysics::addBox(const BoxBody& s) {
  auto b = std::make_unique<Body>();
  b->spec = s;
  b->shape = makeShape(s);
  b->rigid = makeBody(s, b->shape.get(), s.mass);
  b->isStatic = s.mass <= 0;
  b->halfDiagonal = std::hypot(s.hx, s.round ? s.hx : s.hy);
  const int id = static_cast<int>(bodies_.size());
  b->rigid->setUserIndex(id);
  if (!b->isStatic) {
    reach_ = std::max(reach_, b->halfDiagonal);
    moving_.push_back(id);
  }
  rigid_.push_back(b->rigid.get());
  placed_.push_back(0);
  bodies_.push_back(std::move(b));
  place(*bodies_.back(), id);
  return id;
}

void RegionPhysics::place(Body& b, int id) {
  placed_[static_cast<std::size_t>(id)] = 1;
  b.home = regionOf(b.rigid->getWorldTransform().getOrigin().x());
  auto& world = regions_[static_cast<std::size_t>(b.home)]->world;
  if (b.isStatic) {
    world.addRigidBody(b.rigid.get(), kGroupStatic, kGroupBox);
    copyStatic(b, id);
  } else {
    world.addRigidBody(b.rigid.get(), kGroupBox, kGroupBox | kGroupStatic | kGroupCopy);
  }
}

void RegionPhysics::unplace(Body& b) {
  for (auto& c : b.copies) regions_[static_cast<std::size_t>(c.region)]->world.removeRigidBody(c.body.get());
  b.copies.clear();
  if (b.home >= 0) regions_[static_cast<std::size_t>(b.home)]->world.removeRigidBody(b.rigid.get());
  b.home = -1;
  placed_[static_cast<std::size_t>(b.rigid->getUserIndex())] = 0;
}

// A static body must be in every strip whose moving bodies may touch it:
// those within reach_ (the largest moving body) of it, with as much again
// for how far they move in a step.
void RegionPhysics::copyStatic(Body& b, int id) {
  for (auto& c : b.copies) regions_[static_cast<std::size_t>(c.region)]->world.removeRigidBody(c.body.get());
  b.copies.clear();
  double x0, x1;
  xRange(*b.rigid, b.halfDiagonal, x0, x1);
  const double margin = 2 * reach_;
  for (int i = 0; i < count(); ++i) {
    const Region& g = *regions_[static_cast<std::size_t>(i)];
    if (i == b.home || x1 < g.lo - margin || x0 > g.hi + margin) continue;
    auto copy = makeBody(b.spec, b.shape.get(), 0);
    copy->setWorldTransform(b.rigid->getWorldTransform());
    copy->setCollisionFlags(copy->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
    copy->setUserIndex(id);
    regions_[static_cast<std::size_t>(i)]->world.addRigidBody(copy.get(), kGroupStatic, kGroupBox);
    b.copies.push_back({i, std::move(copy)});
  }
}

// A moving body within reach of another strip is there, for this step, as a
// kinematic body at its pose with its velocity: Bullet works the velocity
// out from the pose a step back (saveKinematicState), so the copy is put
// there first. Copies that go and come are queued (see step()).
void RegionPhysics::refreshCopies(Body& b, int id) {
  double x0, x1;
  xRange(*b.rigid, b.halfDiagonal, x0, x1);
  const double margin = 2 * reach_;
  const Region& home = *regions_[static_cast<std::size_t>(b.home)];
  int want[PhysicsRegions::kMax];
  int n = 0;
  if (x0 <= home.lo + margin || x1 >= home.hi - margin)  // most bodies are well inside their strip
    for (int i = 0; i < count(); ++i) {
      const Region& g = *regions_[static_cast<std::size_t>(i)];
      if (i != b.home && x1 >= g.lo - margin && x0 <= g.hi + margin) want[n++] = i;
    }
  if (n == 0 && b.copies.empty()) return;
  std::size_t kept = 0;
  for (Body::Copy& c : b.copies) {
    if (std::find(want, want + n, c.region) != want + n) {
      if (&b.copies[kept] != &c) b.copies[kept] = std::move(c);
      ++kept;
      continue;
    }
    regions_[static_cast<std::size_t>(c.region)]->leaving.push_back(c.body.get());
    retired_.push_back(std::move(c.body));  // kept until it is out of its strip
  }
  b.copies.resize(kept);
  for (int k = 0; k < n; ++k) {
    if (std::any_of(b.copies.begin(), b.copies.end(), [&](const Body::Copy& c) { return c.region == want[k]; })) continue;
    auto copy = makeBody(b.spec, b.shape.get(), 0);
    copy->setCollisionFlags(copy->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    copy->setActivationState(DISABLE_DEACTIVATION);
    copy->setUserIndex(id);
    regions_[static_cast<std::size_t>(want[k])]->coming.push_back({copy.get(), kGroupCopy, kGroupBox});
    b.copies.push_back({want[k], std::move(copy)});
  }
  const btTransform& now = b.rigid->getWorldTransform();
  btTransform before;
  btTransformUtil::integrateTransform(now, -b.rigid->getLinearVelocity(), -b.rigid->getAngularVelocity(),
                                      btScalar(timestep_), before);
  for (auto& c : b.copies) {
    c.body->setWorldTransform(now);
    c.body->setInterpolationWorldTransform(before);
  }
}

void RegionPhysics::detach(int id) {
  Body* b = bodies_[static_cast<std::size_t>(id)].get();
  if (!b || b->home < 0) return;
  unplace(*b);
  std::erase(moving_, id);
}

void RegionPhysics::attachStatic(int id, double x, double y, double yaw) {
  Body& b = *bodies_[static_cast<std::size_t>(id)];
  unplace(b);
  std::erase(moving_, id);
  makeStaticAt(*b.rigid, transformOf(x, y, b.spec.z, yaw));
  b.isStatic = true;
  place(b, id);
}

void RegionPhysics::setVelocity(int id, double vx, double vy) {
  setPlanarVelocity(*rigid_[static_cast<std::size_t>(id)], vx, vy);
}

void RegionPhysics::setSpin(int id, double w) {
  setPlanarSpin(*rigid_[static_cast<std::size_t>(id)], w);
}

void RegionPhysics::setPose(int id, double x, double y, double yaw) {
  Body& b = *bodies_[static_cast<std::size_t>(id)];
  const btTransform t = transformOf(x, y, b.spec.z, yaw);
  if (b.isStatic && b.home >= 0) {
    // Static bodies' bounds are never refreshed by Bullet: put it in again.
    unplace(b);
    b.rigid->setWorldTransform(t);
    place(b, id);
    return;
  }
  b.rigid->setWorldTransform(t);
  b.rigid->setInterpolationWorldTransform(t);
  b.rigid->activate(true);
}

Pose RegionPhysics::pose(int id) const {
  return planarPose(*rigid_[static_cast<std::size_t>(id)]);
}

void RegionPhysics::velocity(int id, double& vx, double& vy) const {
  const btVector3& v = rigid_[static_cast<std::size_t>(id)]->getLinearVelocity();
  vx = v.x();
  vy = v.y();
}

bool RegionPhysics::awake(int id) const {
  const auto i = static_cast<std::size_t>(id);
  return placed_[i] && rigid_[i]->isActive() && !rigid_[i]->isStaticObject();
}

void RegionPhysics::step(const std::function<void(std::size_t, const std::function<void(std::size_t)>&)>& forEach) {
  // Which moving bodies need seeing to (a strip to move to, copies, a border
  // near): found in parallel, as most are well inside their strip.
  const std::size_t n = moving_.size();
  attention_.assign(n, 0);
  const double margin = 2 * reach_;
  constexpr std::size_t kChunk = 1024;
  forEach((n + kChunk - 1) / kChunk, [&](std::size_t c) {
    for (std::size_t i = c * kChunk, end = std::min(n, i + kChunk); i < end; ++i) {
      const Body& b = *bodies_[static_cast<std::size_t>(moving_[i])];
      const double x = b.rigid->getWorldTransform().getOrigin().x();
      const Region& home = *regions_[static_cast<std::size_t>(b.home)];
      attention_[i] = regionOf(x) != b.home || !b.copies.empty() || x - b.halfDiagonal <= home.lo + margin ||
                      x + b.halfDiagonal >= home.hi - margin;
    }
  });
  // Then serially and in id order, which bodies and copies leave and enter
  // which strip; each strip then takes its own out and then in, in that
  // order, all strips at once. So every strip's world sees the same
  // sequence of removals and additions whatever runs the steps, and a body
  // is out of one strip before it enters another (its broadphase handle is
  // the one thing two strips share).
  for (std::size_t i = 0; i < n; ++i) {
    if (!attention_[i]) continue;
    Body& b = *bodies_[static_cast<std::size_t>(moving_[i])];
    const int now = regionOf(b.rigid->getWorldTransform().getOrigin().x());
    if (now == b.home) continue;
    regions_[static_cast<std::size_t>(b.home)]->leaving.push_back(b.rigid.get());
    b.home = now;
    regions_[static_cast<std::size_t>(now)]->coming.push_back({b.rigid.get(), kGroupBox, kGroupBox | kGroupStatic | kGroupCopy});
  }
  for (std::size_t i = 0; i < n; ++i)
    if (attention_[i]) refreshCopies(*bodies_[static_cast<std::size_t>(moving_[i])], moving_[i]);
  forEach(regions_.size(), [this](std::size_t i) {
    Region& g = *regions_[i];
    for (btRigidBody* b : g.leaving) g.world.removeRigidBody(b);
    g.leaving.clear();
  });
  retired_.clear();
  forEach(regions_.size(), [this](std::size_t i) {
    Region& g = *regions_[i];
    for (const Region::Coming& c : g.coming) g.world.addRigidBody(c.body, c.group, c.mask);
    g.coming.clear();
  });
  if (reach_ > copiedReach_) {  // a larger moving body came: static copies must reach further
    copiedReach_ = reach_;
    for (std::size_t id = 0; id < bodies_.size(); ++id)
      if (bodies_[id] && bodies_[id]->isStatic && bodies_[id]->home >= 0) copyStatic(*bodies_[id], static_cast<int>(id));
  }
  forEach(regions_.size(), [this](std::size_t i) {
    regions_[i]->world.stepSimulation(btScalar(timestep_), 0, btScalar(timestep_));
  });
}

Physics::RayResult RegionPhysics::rayTest(double x, double y, double z, double dx, double dy, double maxDistance) const {
  const btVector3 from{btScalar(x), btScalar(y), btScalar(z)};
  const btVector3 to(btScalar(x + dx * maxDistance), btScalar(y + dy * maxDistance), btScalar(z));
  Physics::RayResult best;
  double bestFraction = std::numeric_limits<double>::infinity();
  for (const auto& g : regions_) {
    const auto hit = closestHit(g->world, from, to);
    if (!hit || hit->second >= bestFraction) continue;
    bestFraction = hit->second;
    best = {hit->first, bestFraction * maxDistance};
  }
  return best;
}

int RegionPhysics::contactPoints() const {
  int n = 0;
  for (const auto& g : regions_) n += contactPointsIn(g->dispatcher);
  return n;
}

}  // namespace ves::core
