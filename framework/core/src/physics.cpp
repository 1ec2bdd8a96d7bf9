#include "ves/core/physics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "physics_impl.h"
#include "physics_regions.h"

namespace ves::core {

// Agents have their velocity set every frame and contacts are few and
// simple (boxes on a plane); four solver iterations settle them.
static constexpr int kSolverIterations = 4;

Physics::Physics(double timestep, std::size_t capacity, Broadphase broadphase, const PhysicsRegions& regions)
    : impl_(std::make_unique<Impl>(regions.count > 1 ? 0 : capacity, broadphase)),
      timestep_(timestep),
      capacity_(std::max<std::size_t>(capacity, 1024)) {
  if (regions.count > 1) split_ = std::make_unique<RegionPhysics>(timestep, regions, capacity_, broadphase, kSolverIterations);
  configurePlanarWorld(impl_->world, kSolverIterations);
}

std::size_t Physics::bodyCount() const { return split_ ? split_->bodies() : impl_->bodies.size(); }
int Physics::regions() const { return split_ ? split_->count() : 1; }
void Physics::setForEach(ForEach forEach) { forEach_ = std::move(forEach); }

Physics::~Physics() {
  split_.reset();
  for (std::size_t i = 0; i < impl_->bodies.size(); ++i)
    if (impl_->inWorld[i]) impl_->world.removeRigidBody(impl_->bodies[i].get());
}

std::unique_ptr<btConvexInternalShape> makeShape(const BoxBody& s) {
  std::unique_ptr<btConvexInternalShape> shape;
  if (s.round) {
    shape = std::make_unique<btCylinderShapeZ>(btVector3(btScalar(s.hx), btScalar(s.hx), btScalar(s.hz)));
    // The margin only rounds the rims (the circle keeps its radius); it must
    // stay well inside a small body.
    shape->setMargin(btScalar(std::min(0.04, 0.2 * std::min(s.hx, s.hz))));
  } else {
    shape = std::make_unique<btBoxShape>(btVector3(btScalar(s.hx), btScalar(s.hy), btScalar(s.hz)));
    // Sharp corners: a margin would round them, and box-box contacts (Bullet's
    // dedicated box-box detector) do not need one.
    shape->setMargin(0);
  }
  return shape;
}

std::unique_ptr<btRigidBody> makeBody(const BoxBody& s, btCollisionShape* shape, double mass) {
  btVector3 inertia(0, 0, 0);
  if (mass > 0) shape->calculateLocalInertia(btScalar(mass), inertia);
  // No motion state: poses are read from the bodies, so Bullet need not copy
  // every transform into one each step.
  btRigidBody::btRigidBodyConstructionInfo info(btScalar(mass), nullptr, shape, inertia);
  info.m_startWorldTransform = transformOf(s.x, s.y, s.z, s.yaw);
  info.m_friction = btScalar(s.friction);
  info.m_restitution = btScalar(s.restitution);
  info.m_linearDamping = btScalar(s.linearDamping);
  info.m_angularDamping = btScalar(s.angularDamping);
  auto body = std::make_unique<btRigidBody>(info);
  body->setFlags(0);  // no gyroscopic term: boxes spin about z only
  if (mass > 0) {
    body->setLinearFactor(btVector3(1, 1, 0));
    body->setAngularFactor(s.rotates ? btVector3(0, 0, 1) : btVector3(0, 0, 0));
  }
  return body;
}

int Physics::addBox(const BoxBody& s) {
  if (bodyCount() >= capacity_)
    throw std::length_error("the world was sized for " + std::to_string(capacity_) + " bodies and one more was added");
  if (split_) return split_->addBox(s);
  std::unique_ptr<btConvexInternalShape> shape = makeShape(s);
  auto body = makeBody(s, shape.get(), s.mass);
  body->setUserIndex(static_cast<int>(impl_->bodies.size()));
  if (s.mass > 0)
    impl_->world.addRigidBody(body.get(), kGroupBox, kGroupBox | kGroupStatic);
  else
    impl_->world.addRigidBody(body.get(), kGroupStatic, kGroupBox);
  impl_->tensorFrom.emplace_back();
  impl_->shapes.push_back(std::move(shape));
  impl_->bodies.push_back(std::move(body));
  impl_->inWorld.push_back(true);
  impl_->specs.push_back(s);
  return static_cast<int>(impl_->bodies.size() - 1);
}

void Physics::addGround(double z) {
  if (bodyCount() >= capacity_) throw std::length_error("no room for the ground body");
  if (split_) {
    split_->addPlaceholder();  // motion is planar: the floor meets nothing
    return;
  }
  auto shape = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), btScalar(z));
  btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, shape.get());
  auto body = std::make_unique<btRigidBody>(info);
  body->setUserIndex(static_cast<int>(impl_->bodies.size()));
  impl_->world.addRigidBody(body.get(), kGroupGround, 0);
  impl_->tensorFrom.emplace_back();
  impl_->shapes.push_back(std::move(shape));
  impl_->bodies.push_back(std::move(body));
  impl_->inWorld.push_back(true);
  impl_->specs.push_back(BoxBody{});
}

void Physics::detach(int id) {
  if (split_) return split_->detach(id);
  auto i = static_cast<std::size_t>(id);
  if (!impl_->inWorld[i]) return;
  impl_->world.removeRigidBody(impl_->bodies[i].get());
  impl_->inWorld[i] = false;
}

void Physics::attachStatic(int id, double x, double y, double yaw) {
  if (split_) return split_->attachStatic(id, x, y, yaw);
  auto i = static_cast<std::size_t>(id);
  btRigidBody* b = impl_->bodies[i].get();
  if (impl_->inWorld[i]) impl_->world.removeRigidBody(b);
  makeStaticAt(*b, transformOf(x, y, impl_->specs[i].z, yaw));
  impl_->tensorFrom[i].reset();
  impl_->world.addRigidBody(b, kGroupStatic, kGroupBox);
  impl_->inWorld[i] = true;
}

void Physics::setVelocity(int id, double vx, double vy) {
  if (split_) return split_->setVelocity(id, vx, vy);
  setPlanarVelocity(*impl_->bodies[static_cast<std::size_t>(id)], vx, vy);
}

void Physics::setSpin(int id, double w) {
  if (split_) return split_->setSpin(id, w);
  setPlanarSpin(*impl_->bodies[static_cast<std::size_t>(id)], w);
}

void Physics::setPose(int id, double x, double y, double yaw) {
  if (split_) return split_->setPose(id, x, y, yaw);
  auto i = static_cast<std::size_t>(id);
  btRigidBody* b = impl_->bodies[i].get();
  btTransform t = transformOf(x, y, impl_->specs[i].z, yaw);
  if (impl_->inWorld[i] && !b->isStaticObject() && !impl_->tensorFrom[i]) {
    impl_->tensorFrom[i] = b->getWorldTransform();
    impl_->staleTensors.push_back(id);
  }
  b->setWorldTransform(t);
  b->setInterpolationWorldTransform(t);
  b->activate(true);
}

Pose Physics::pose(int id) const {
  if (split_) return split_->pose(id);
  return planarPose(*impl_->bodies[static_cast<std::size_t>(id)]);
}

void Physics::velocity(int id, double& vx, double& vy) const {
  if (split_) return split_->velocity(id, vx, vy);
  const btVector3& v = impl_->bodies[static_cast<std::size_t>(id)]->getLinearVelocity();
  vx = v.x();
  vy = v.y();
}

bool Physics::awake(int id) const {
  if (split_) return split_->awake(id);
  auto i = static_cast<std::size_t>(id);
  return impl_->inWorld[i] && impl_->bodies[i]->isActive() && !impl_->bodies[i]->isStaticObject();
}

void Physics::step() {
  if (split_) {
    static const ForEach serial = [](std::size_t n, const std::function<void(std::size_t)>& f) {
      for (std::size_t i = 0; i < n; ++i) f(i);
    };
    split_->step(forEach_ ? forEach_ : serial);
    return;
  }
  impl_->world.stepSimulation(btScalar(timestep_), 0, btScalar(timestep_));
  // Bodies integrated in this step have a tensor of where they are now.
  std::erase_if(impl_->staleTensors, [&](int id) {
    const auto i = static_cast<std::size_t>(id);
    if (impl_->inWorld[i] && !impl_->bodies[i]->isActive()) return false;
    impl_->tensorFrom[i].reset();
    return true;
  });
}

Physics::RayResult Physics::rayTest(double x, double y, double z, double dx, double dy, double maxDistance) const {
  if (split_) return split_->rayTest(x, y, z, dx, dy, maxDistance);
  const btVector3 from{btScalar(x), btScalar(y), btScalar(z)};
  btVector3 to(btScalar(x + dx * maxDistance), btScalar(y + dy * maxDistance), btScalar(z));
  RayResult r;
  if (const auto hit = closestHit(impl_->world, from, to)) r = {hit->first, hit->second * maxDistance};
  return r;
}


}  // namespace ves::core
