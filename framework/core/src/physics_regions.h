#pragma once
// A world's Bullet dynamics split into vertical strips, each its own
// btDiscreteDynamicsWorld, stepped in parallel (Debian's Bullet is built
// without BT_THREADSAFE, so one world cannot be stepped on several threads;
// separate worlds share no state but a few statistics counters).
//
// A body lives in the strip its centre is in ("home") and moves to another
// strip when its centre crosses over, between steps. Strips meet through
// copies: a static body is copied, static, into every strip it reaches; a
// moving body near a border is copied into the neighbouring strip as a
// kinematic body with its pose and velocity at the start of the step, so the
// bodies there collide with it as with an obstacle that moves on. A contact
// across a border is therefore solved twice, once on each side, each side
// treating the other as unmovable: close to ARGoS's several physics engines
// (where bodies in different engines do not meet at all), not identical to
// one world. The strip count is the scenario's, never the thread count's,
// so results do not depend on threads.
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "ves/core/physics.h"

class btRigidBody;

namespace ves::core {

class RegionPhysics {
 public:
  // capacity: the most bodies the world holds; kind: sweep and prune (sized
  // for them) or the dynamic tree in every strip.
  RegionPhysics(double timestep, const PhysicsRegions& regions, std::size_t capacity, Broadphase kind, int solverIterations);
  ~RegionPhysics();
  RegionPhysics(const RegionPhysics&) = delete;
  RegionPhysics& operator=(const RegionPhysics&) = delete;

  int addBox(const BoxBody& spec);
  int addPlaceholder();  // an id with no body (the ground: planar motion needs none)
  void detach(int body);
  void attachStatic(int body, double x, double y, double yaw);
  void setVelocity(int body, double vx, double vy);
  void setSpin(int body, double w);
  void setPose(int body, double x, double y, double yaw);
  Pose pose(int body) const;
  void velocity(int body, double& vx, double& vy) const;
  bool awake(int body) const;
  // forEach(n, f) runs f(0..n-1), in any order and on any threads.
  void step(const std::function<void(std::size_t, const std::function<void(std::size_t)>&)>& forEach);
  Physics::RayResult rayTest(double x, double y, double z, double dx, double dy, double maxDistance) const;
  int contactPoints() const;
  int count() const;
  std::size_t bodies() const;

 private:
  struct Region;
  struct Body;
  int regionOf(double x) const;
  void place(Body& b, int id);          // into the home strip its pose says
  void unplace(Body& b);                // out of every strip
  void copyStatic(Body& b, int id);     // static copies into the strips it reaches
  void refreshCopies(Body& b, int id);  // a moving body's kinematic copies, for this step
  double timestep_;
  double minX_, width_;
  double reach_ = 0;  // the largest half-diagonal of a moving body: how near a border contacts can start
  double copiedReach_ = 0;  // reach_ when the static copies were last made
  std::vector<std::unique_ptr<Region>> regions_;
  std::vector<std::unique_ptr<Body>> bodies_;
  // By id, flat for the calls made for every agent every frame.
  std::vector<btRigidBody*> rigid_;
  std::vector<std::uint8_t> placed_;  // in some strip
  std::vector<int> moving_;  // ids of bodies in physics that move, ascending
  std::vector<std::uint8_t> attention_;  // by index in moving_, this step
  std::vector<std::unique_ptr<btRigidBody>> retired_;  // copies no longer wanted, until out of their strip
};

}  // namespace ves::core
