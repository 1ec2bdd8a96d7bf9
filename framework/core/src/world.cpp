#include "ves/core/world.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "physics_state.h"

namespace ves::core {

const char* phaseName(Phase p) {
  static const char* names[] = {"sense", "control", "act", "physics", "post"};
  return names[static_cast<int>(p)];
}

World::World(const WorldConfig& config)
    : config_(config),
      physics_(config.timestep, config.bodies, config.broadphase, {config.physicsRegions, config.minX, config.maxX, config.minY, config.maxY}),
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

void World::addSystem(ReadPhase phase, std::string name, Reader system, int priority) {
  insert(phaseOf(phase), {std::move(name), [run = std::move(system)](World& w) { run(std::as_const(w)); }, priority});
}

void World::addSystem(WritePhase phase, std::string name, Writer system, int priority) {
  insert(phaseOf(phase), {std::move(name), std::move(system), priority});
}

void World::insert(Phase phase, Named system) {
  auto& list = systems_[static_cast<std::size_t>(phase)];
  // After every system of the same or a lower priority.
  auto at = std::upper_bound(list.begin(), list.end(), system.priority,
                             [](int priority, const Named& s) { return priority < s.priority; });
  list.insert(at, std::move(system));
}

void World::setForEach(Physics::ForEach forEach) {
  forEach_ = forEach;
  physics_.setForEach(std::move(forEach));
}

void World::syncFromPhysics() {
  // Poses and grid bounds are copied in parallel (each entity its own), the
  // grid's cell lists then changed in turn, for those whose cells changed.
  constexpr std::size_t kChunk = 512;
  const std::size_t n = dynamic_.size();
  moved_.assign(n, 0);
  auto copy = [&](std::size_t chunk) {
    for (std::size_t i = chunk * kChunk, end = std::min(n, i + kChunk); i < end; ++i) {
      const EntityId id = dynamic_[i];
      Entity& e = entities_[id];
      if (!physics_.awake(e.body)) continue;  // sleeping bodies have not moved
      Pose p = physics_.pose(e.body);
      e.box.x = p.x;
      e.box.y = p.y;
      e.box.setYaw(p.yaw);
      moved_[i] = e.inGrid ? (grid_.moved(id, e.box) ? 2 : 1) : 0;
    }
  };
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  if (forEach_ && chunks > 1)
    forEach_(chunks, copy);
  else
    for (std::size_t c = 0; c < chunks; ++c) copy(c);
  if (std::any_of(moved_.begin(), moved_.end(), [](std::uint8_t m) { return m != 0; })) grid_.changed();
  for (std::size_t i = 0; i < n; ++i)
    if (moved_[i] == 2) grid_.update(dynamic_[i], entities_[dynamic_[i]].box);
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

namespace {
constexpr std::uint32_t kWorldMagic = 0x56455357;  // "VESW"

void putText(ByteWriter& w, const std::string& s) {
  w.put(static_cast<std::uint32_t>(s.size()));
  w.putBytes(s.data(), s.size());
}
std::string getText(ByteReader& r) {
  const auto n = r.get<std::uint32_t>();
  if (!r.canHold(n, 1)) throw std::runtime_error("a saved text is impossibly long");
  std::string s(n, '\0');
  r.getBytes(s.data(), n);
  return s;
}
}  // namespace

// Field by field: a struct's padding would put stray bytes in the file.
static void putEntity(ByteWriter& w, const Entity& e) {
  const Footprint& f = e.box;
  for (double v : {f.x, f.y, f.yaw, f.hx, f.hy, f.z0, f.z1, f.cosYaw, f.sinYaw}) w.put(v);
  w.put(static_cast<std::uint8_t>(f.round));
  for (float c : {e.colour.r, e.colour.g, e.colour.b, e.colour.a}) w.put(c);
  w.put(static_cast<std::uint8_t>(e.motion));
  w.put(e.body);
  w.put(e.tag);
  w.put(static_cast<std::uint8_t>(e.inGrid));
}

static Entity getEntity(ByteReader& r) {
  Entity e;
  Footprint& f = e.box;
  for (double* v : {&f.x, &f.y, &f.yaw, &f.hx, &f.hy, &f.z0, &f.z1, &f.cosYaw, &f.sinYaw}) *v = r.get<double>();
  const auto round = r.get<std::uint8_t>();
  for (float* c : {&e.colour.r, &e.colour.g, &e.colour.b, &e.colour.a}) *c = r.get<float>();
  const auto motion = r.get<std::uint8_t>();
  e.body = r.get<int>();
  e.tag = r.get<std::uint32_t>();
  const auto inGrid = r.get<std::uint8_t>();
  if (round > 1 || inGrid > 1 || motion > static_cast<std::uint8_t>(Motion::Detached))
    throw std::runtime_error("the saved world has an entity in an impossible state");
  for (double v : {f.x, f.y, f.yaw, f.hx, f.hy, f.z0, f.z1, f.cosYaw, f.sinYaw})
    if (!std::isfinite(v)) throw std::runtime_error("the saved world has an entity in an impossible state");
  f.round = round == 1;
  e.inGrid = inGrid == 1;
  e.motion = static_cast<Motion>(motion);
  return e;
}

std::string World::saveState() const {
  ByteWriter w;
  w.put(kWorldMagic);
  w.put(frame_);
  w.put(static_cast<std::uint32_t>(entities_.size()));
  for (const Entity& e : entities_) putEntity(w, e);
  w.put(static_cast<std::uint32_t>(dynamic_.size()));
  for (EntityId id : dynamic_) w.put(id);
  const auto& cells = grid_.cellLists();
  w.put(static_cast<std::uint32_t>(cells.size()));
  for (const auto& list : cells) {
    w.put(static_cast<std::uint32_t>(list.size()));
    for (EntityId id : list) w.put(id);
  }
  w.put(static_cast<std::uint32_t>(log_.events().size()));
  for (const Event& e : log_.events()) {
    w.put(e.frame);
    putText(w, e.kind);
    w.put(e.agent);
    w.put(e.entity);
    w.put(e.cellX);
    w.put(e.cellY);
    putText(w, e.detail);
  }
  putText(w, physics_.saveState());
  return std::move(w.bytes());
}

void World::loadState(const std::string& bytes) {
  ByteReader r(bytes);
  if (r.get<std::uint32_t>() != kWorldMagic) throw std::runtime_error("not a VES world state");
  const auto frame = r.get<std::uint64_t>();
  if (r.get<std::uint32_t>() != entities_.size()) throw std::runtime_error("the saved world has another number of entities");
  std::vector<Entity> entities;
  entities.reserve(entities_.size());
  for (EntityId id = 0; id < entities_.size(); ++id) {
    entities.push_back(getEntity(r));
    const Entity& e = entities.back();
    const Footprint &f = e.box, &built = entities_[id].box;
    if (e.body != entities_[id].body) throw std::runtime_error("the saved world's entities do not match this scenario's");
    // Sizes never change once built, and nothing lies far outside the world:
    // a crafted state with a body a million feet wide would pass every other check.
    if (f.hx != built.hx || f.hy != built.hy || std::fabs((f.z1 - f.z0) - (built.z1 - built.z0)) > 1e-9 * (1 + built.z1 - built.z0) ||
        f.round != built.round)
      throw std::runtime_error("the saved world has entity " + std::to_string(id) + " of another size than this scenario builds");
    const double reachX = config_.maxX - config_.minX, reachY = config_.maxY - config_.minY;
    if (f.x < config_.minX - reachX || f.x > config_.maxX + reachX || f.y < config_.minY - reachY || f.y > config_.maxY + reachY ||
        std::fabs(f.z0) > reachX + reachY || std::fabs(f.cosYaw * f.cosYaw + f.sinYaw * f.sinYaw - 1) > 1e-6)
      throw std::runtime_error("the saved world has entity " + std::to_string(id) + " in an impossible place");
  }
  const auto dynamicCount = r.get<std::uint32_t>();
  if (dynamicCount > entities_.size() || !r.canHold(dynamicCount, sizeof(EntityId)))
    throw std::runtime_error("the saved world has too many moving entities");
  std::vector<EntityId> dynamic(dynamicCount);
  for (EntityId& id : dynamic) {
    id = r.get<EntityId>();
    if (id >= entities_.size() || entities[id].motion != Motion::Dynamic)
      throw std::runtime_error("the saved world names a moving entity that does not exist");
  }
  const auto cellCount = r.get<std::uint32_t>();
  if (cellCount != grid_.cellCount()) throw std::runtime_error("the saved ray grid has another number of cells");
  std::vector<std::vector<EntityId>> cells(cellCount);
  for (auto& list : cells) {
    const auto size = r.get<std::uint32_t>();
    if (size > entities_.size() || !r.canHold(size, sizeof(EntityId))) throw std::runtime_error("the saved ray grid lists too many entities in a cell");
    list.resize(size);
    for (EntityId& id : list) {
      id = r.get<EntityId>();
      if (id >= entities_.size()) throw std::runtime_error("the saved ray grid lists an entity that does not exist");
    }
  }
  const auto eventCount = r.get<std::uint32_t>();
  // An event is at least its frame, agent, entity, cell and two text lengths.
  if (!r.canHold(eventCount, 8 + 4 * 4 + 2 * 4)) throw std::runtime_error("the saved world has too many events");
  std::vector<Event> events(eventCount);
  for (Event& e : events) {
    e.frame = r.get<std::uint64_t>();
    e.kind = getText(r);
    e.agent = r.get<int>();
    e.entity = r.get<EntityId>();
    e.cellX = r.get<int>();
    e.cellY = r.get<int>();
    e.detail = getText(r);
  }
  const std::string physics = getText(r);
  if (!r.done()) throw std::runtime_error("the saved world has bytes left over");
  // Bullet's state is checked whole before it changes anything; if it is
  // refused, this world is left as it was.
  physics_.loadState(physics);
  for (EntityId id = 0; id < entities_.size(); ++id) entities_[id] = entities[id];
  grid_.restoreCells(entities_, std::move(cells));
  dynamic_ = std::move(dynamic);
  log_.replace(std::move(events));
  frame_ = frame;
}

}  // namespace ves::core
