#pragma once
// Bullet dynamics for planar worlds: boxes slide and spin on the floor, never
// leave it. Bullet headers stay in physics.cpp so the core's users do not
// parse them.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>

namespace ves::core {

struct BoxBody {
  double x = 0, y = 0, z = 0.5, yaw = 0;
  double hx = 0.5, hy = 0.5, hz = 0.5;
  double mass = 0;  // 0 = static
  double friction = 0.5;
  double restitution = 0;
  double linearDamping = 0;
  double angularDamping = 0;
  bool rotates = true;  // may spin about z when pushed
  bool round = false;   // an upright cylinder of radius hx instead of a box
};

struct Pose {
  double x = 0, y = 0, yaw = 0;
};

// sized: sweep and prune up to 8,192 bodies, Bullet's dynamic AABB tree
// beyond (what worlds use). dynamicTree: the tree with its ray accelerator at
// any size, as a Bullet user would set up a world (the reference benchmarks
// compare with).
enum class Broadphase { sized, dynamicTree };

// Bullet worlds side by side: `count` vertical strips of equal width over
// [minX, maxX] (of the area [minX, maxX] x [minY, maxY] bodies stay near),
// each its own Bullet world, stepped in parallel; bodies meet
// across a border through copies (src/physics_regions.h says how). One strip
// is one Bullet world, as before. The count changes courses (contacts across
// a border are solved differently), threads never do.
struct PhysicsRegions {
  int count = 1;
  double minX = 0, maxX = 0, minY = 0, maxY = 0;
  static constexpr int kMax = 64;
};

class RegionPhysics;

class Physics {
 public:
  // capacity: the most bodies (ground included) this world will hold; adding
  // more throws std::length_error.
  Physics(double timestep, std::size_t capacity, Broadphase broadphase = Broadphase::sized,
          const PhysicsRegions& regions = {});
  ~Physics();
  Physics(const Physics&) = delete;
  Physics& operator=(const Physics&) = delete;

  int addBox(const BoxBody& spec);
  void addGround(double z);
  // Take a body out of the simulation (e.g. picked up); it keeps its handle.
  void detach(int body);
  // Put a body back as static at a pose (e.g. attached to a structure).
  void attachStatic(int body, double x, double y, double yaw);
  void setVelocity(int body, double vx, double vy);
  void setSpin(int body, double radiansPerSecond);  // about z (a body that rotates)
  void setPose(int body, double x, double y, double yaw);
  Pose pose(int body) const;
  // Linear velocity in the plane as the last step left it (after contacts).
  void velocity(int body, double& vx, double& vy) const;
  bool awake(int body) const;
  void step();
  // How step() runs the regions' steps: forEach(n, f) calls f(0..n-1) in any
  // order, on any threads (e.g. the simulation's thread arena). Unset: in turn.
  using ForEach = std::function<void(std::size_t, const std::function<void(std::size_t)>&)>;
  void setForEach(ForEach forEach);
  int regions() const;

  struct RayResult {
    int body = -1;  // -1: no hit
    double distance = 0;
  };
  // Bullet's own closest-hit ray test (btCollisionWorld::rayTest), horizontal
  // at height z: the reference the ray grid is checked and measured against.
  // Bullet's default cast against convex shapes (subsimplex) is accurate to
  // about 0.01 ft; its GJK cast was seen to miss clear hits and to be off by
  // half a foot, so it is not offered.
  RayResult rayTest(double x, double y, double z, double dx, double dy, double maxDistance) const;

  double timestep() const { return timestep_; }

  // Checkpoints: Bullet's whole state as bytes (bodies, the sweep-and-prune
  // axes and handles, the pair cache in its order, every contact manifold with
  // its points), so that a world rebuilt from the same scenario and given
  // them steps exactly as the saved one would have. Empty: it can be saved;
  // else why not (the dynamic tree broadphase, round bodies).
  std::string checkpointProblem() const;
  int contactPoints() const;  // points in all contact manifolds now (tests look for worlds in contact)
  std::string saveState() const;
  void loadState(const std::string& bytes);  // throws std::runtime_error for a state of another world

 private:
  struct Impl;
  std::size_t bodyCount() const;
  std::unique_ptr<Impl> impl_;
  std::unique_ptr<RegionPhysics> split_;  // set when the world is split into regions
  ForEach forEach_;
  double timestep_;
  std::size_t capacity_;
};

}  // namespace ves::core
