#include "ves/core/world.h"

#include <algorithm>

namespace ves::core {

const char* phaseName(Phase p) {
  static const char* names[] = {"sense", "control", "act", "physics", "post"};
  return names[static_cast<int>(p)];
}

World::World(const WorldConfig& config)
    : config_(config),
      physics_(config.timestep, config.bodies, config.broadphase),
      grid_(config.minX, config.minY, config.maxX, config.maxY, config.cellSize),
      seeds_(config.seed) {
  physics_.addGround(0);
}

EntityId World::addBox(const BoxEntity& spec) {
  Entity e;
  e.box.x = spec.body.x;
  e.box.y = spec.body.y;
  e.box.setYaw(spec.body.yaw);
  e.box.hx = spec.body.hx;
  e.box.hy = spec.body.hy;
  e.box.z0 = spec.body.z - spec.body.hz;
  e.box.z1 = spec.body.z + spec.body.hz;
  e.box.round = spec.body.round;
  if (e.box.round) e.box.hy = e.box.hx;
  e.colour = spec.colour;
  e.tag = spec.tag;
  e.inGrid = spec.inGrid;
  e.motion = spec.body.mass > 0 ? Motion::Dynamic : Motion::Static;
  e.body = physics_.addBox(spec.body);
  EntityId id = entities_.add(e);
  if (e.inGrid) grid_.insert(id, e.box);
  if (e.motion == Motion::Dynamic) dynamic_.push_back(id);
  return id;
}

void World::detach(EntityId id) {
  Entity& e = entities_[id];
  physics_.detach(e.body);
  e.motion = Motion::Detached;
  dynamic_.erase(std::remove(dynamic_.begin(), dynamic_.end(), id), dynamic_.end());
}

void World::makeStatic(EntityId id, double x, double y, double yaw) {
  Entity& e = entities_[id];
  physics_.attachStatic(e.body, x, y, yaw);
  e.motion = Motion::Static;
  dynamic_.erase(std::remove(dynamic_.begin(), dynamic_.end(), id), dynamic_.end());
  double height = e.box.z1 - e.box.z0;
  place(id, x, y, yaw, 0, height);
}

void World::place(EntityId id, double x, double y, double yaw, double z0, double z1) {
  Entity& e = entities_[id];
  e.box.x = x;
  e.box.y = y;
  e.box.setYaw(yaw);
  e.box.z0 = z0;
  e.box.z1 = z1;
  if (e.motion != Motion::Detached) physics_.setPose(e.body, x, y, yaw);
  if (e.inGrid) grid_.update(id, e.box);
}

void World::setVelocity(EntityId id, Vec2 v) { physics_.setVelocity(entities_[id].body, v.x, v.y); }
Vec2 World::velocity(EntityId id) const {
  const int body = entities_[id].body;
  if (body < 0) return {};
  Vec2 v;
  physics_.velocity(body, v.x, v.y);
  return v;
}
void World::setSpin(EntityId id, double radiansPerSecond) { physics_.setSpin(entities_[id].body, radiansPerSecond); }

void World::addSystem(Phase phase, std::string name, System system) {
  systems_[static_cast<std::size_t>(phase)].push_back({std::move(name), std::move(system)});
}

void World::syncFromPhysics() {
  for (EntityId id : dynamic_) {
    Entity& e = entities_[id];
    if (!physics_.awake(e.body)) continue;  // sleeping bodies have not moved
    Pose p = physics_.pose(e.body);
    e.box.x = p.x;
    e.box.y = p.y;
    e.box.setYaw(p.yaw);
    if (e.inGrid) grid_.update(id, e.box);
  }
}

void World::step() {
  ++frame_;  // systems see the number of the frame being run, 1-based
  for (int p = 0; p < kPhaseCount; ++p) {
    if (static_cast<Phase>(p) == Phase::physics) {
      physics_.step();
      syncFromPhysics();
    }
    for (Named& s : systems_[static_cast<std::size_t>(p)]) s.run(*this);
  }
}

}  // namespace ves::core
