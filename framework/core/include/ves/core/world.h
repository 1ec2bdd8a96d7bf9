#pragma once
// The simulation kernel: entities, physics, the ray grid, seeded streams, the
// event log and the fixed-phase frame loop. One frame is one physics step;
// each frame runs the phases in order, each over all of its systems:
//   sense -> control -> act -> physics -> post
// The physics phase steps Bullet and copies moved bodies into the entity
// store and grid before its own systems run.
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ves/core/entity.h"
#include "ves/core/event_log.h"
#include "ves/core/physics.h"
#include "ves/core/ray_grid.h"
#include "ves/core/rng.h"

namespace ves::core {

enum class Phase : int { sense = 0, control, act, physics, post };
inline constexpr int kPhaseCount = 5;
const char* phaseName(Phase p);
// The phases split by what their systems may touch, so the type system keeps
// the parallel ones read-only (gz-sim's PreUpdate/Update/PostUpdate): sense
// and control systems get a const World, act, physics and post a mutable one.
enum class ReadPhase : int { sense = 0, control = 1 };
enum class WritePhase : int { act = 2, physics = 3, post = 4 };
constexpr Phase phaseOf(ReadPhase p) { return static_cast<Phase>(p); }
constexpr Phase phaseOf(WritePhase p) { return static_cast<Phase>(p); }

struct WorldConfig {
  double minX = -25.5, minY = -25.5, maxX = 25.5, maxY = 25.5;  // region the grid covers
  double cellSize = 1.0;
  double timestep = 1.0 / 60.0;
  std::uint64_t seed = 1;
  // Bodies the world will hold, the ground included: Bullet's broadphase is
  // sized for them once, so world plugins say how many they will add.
  std::size_t bodies = 1024;
  Broadphase broadphase = Broadphase::sized;
  // Bullet worlds side by side in strips across the grid's x range (Physics
  // says how); 1: one Bullet world.
  int physicsRegions = 1;
  static constexpr std::size_t kMaxBodies = 1'000'000;
};

struct BoxEntity {
  BoxBody body;            // pose, size and physics properties; mass 0 = static
  Colour colour;
  std::uint32_t tag = 0;
  bool inGrid = true;
};

class World {
 public:
  explicit World(const WorldConfig& config);

  EntityId addBox(const BoxEntity& spec);
  // Out of physics; its owner moves it with place() (e.g. a carried block).
  void detach(EntityId id);
  // Into physics as a static body at the pose (e.g. an attached block).
  void makeStatic(EntityId id, double x, double y, double yaw);
  // Teleport an entity; physics, store and grid agree afterwards.
  void place(EntityId id, double x, double y, double yaw, double z0, double z1);
  void setVelocity(EntityId id, Vec2 v);
  void setSpin(EntityId id, double radiansPerSecond);
  // Planar velocity of a body as the last physics step left it (zero for
  // entities without a body). A read: safe from the sense and control phases.
  Vec2 velocity(EntityId id) const;

  using Reader = std::function<void(const World&)>;
  using Writer = std::function<void(World&)>;
  // Within a phase systems run by ascending priority, in the order added for
  // equal priorities (world plugins use 0, the agents' host 100).
  void addSystem(ReadPhase phase, std::string name, Reader system, int priority = 0);
  void addSystem(WritePhase phase, std::string name, Writer system, int priority = 0);
  void step();  // one frame

  // Between steps: frames run so far. During a step: the number of the frame
  // being run (1-based), so an event stamped "frame N" happened in the Nth frame.
  std::uint64_t frame() const { return frame_; }
  double time() const { return static_cast<double>(frame_) * config_.timestep; }
  double timestep() const { return config_.timestep; }
  const WorldConfig& config() const { return config_; }

  EntityStore& entities() { return entities_; }
  const EntityStore& entities() const { return entities_; }
  // How the frame loop's own loops (physics regions, copying poses back) run
  // over many items: forEach(n, f) calls f(0..n-1) on any threads.
  void setForEach(Physics::ForEach forEach);
  Physics& physics() { return physics_; }
  const Physics& physics() const { return physics_; }
  const RayGrid& grid() const { return grid_; }
  const SeedSequence& seeds() const { return seeds_; }
  EventLog& log() { return log_; }
  const EventLog& log() const { return log_; }

  // Checkpoints: everything the kernel keeps (frame, entity records, the
  // grid's lists, the event log, Bullet's state) as bytes, and back into a
  // world built from the same scenario. Throws std::runtime_error for bytes
  // of another world or cut short.
  std::string saveState() const;
  void loadState(const std::string& bytes);

  RayHit cast(Vec2 origin, Vec2 direction, double maxDistance, double height, EntityId ignoreA = kNoEntity,
              EntityId ignoreB = kNoEntity) const {
    return grid_.cast(entities_, origin, direction, maxDistance, height, ignoreA, ignoreB);
  }
  void castRing(Vec2 origin, const RayRing& ring, double maxDistance, double height, EntityId ignore,
                RayHit* out) const {
    grid_.castRing(entities_, origin, ring, maxDistance, height, ignore, out);
  }
  void castFan(Vec2 origin, double angle, double step, int count, double maxDistance, double height, EntityId ignore,
               RayHit* out) const {
    grid_.castFan(entities_, origin, angle, step, count, maxDistance, height, ignore, out);
  }


 private:
  void syncFromPhysics();

  WorldConfig config_;
  EntityStore entities_;
  Physics physics_;
  RayGrid grid_;
  SeedSequence seeds_;
  EventLog log_;
  std::uint64_t frame_ = 0;
  struct Named { std::string name; Writer run; int priority; };
  void insert(Phase phase, Named system);
  std::array<std::vector<Named>, kPhaseCount> systems_;
  std::vector<EntityId> dynamic_;  // entities physics may move
  std::vector<std::uint8_t> moved_;  // by index in dynamic_: the last step moved it
  Physics::ForEach forEach_;
};

}  // namespace ves::core
