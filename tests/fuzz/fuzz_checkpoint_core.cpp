// The kernel state of a forged checkpoint: anyone can recompute its digest (an
// unkeyed FNV-1a), so only the state's own checks stand between these bytes
// and the world. Loaded into a small world of walls, blocks and movers, which
// then senses as agents do (rings and fans of rays from every mover, at the
// heights sensors use) and steps: the bytes may be refused
// (std::runtime_error), never crash, before or after loading. A forged
// entity a million feet wide crashed the next step's sonar ring once.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "ves/core/ray_grid.h"
#include "ves/core/rng.h"
#include "ves/core/world.h"

namespace {

std::unique_ptr<ves::core::World> smallWorld() {
  using namespace ves::core;
  WorldConfig c;
  c.minX = c.minY = -10;
  c.maxX = c.maxY = 10;
  c.cellSize = 1;
  c.bodies = 64;
  auto w = std::make_unique<World>(c);
  for (int i = 0; i < 4; ++i) {
    BoxEntity wall;
    wall.body = {i < 2 ? (i ? 9.5 : -9.5) : 0, i < 2 ? 0 : (i == 2 ? 9.5 : -9.5), 1, 0, i < 2 ? 0.5 : 10, i < 2 ? 10 : 0.5, 1, 0};
    w->addBox(wall);
  }
  for (int i = 0; i < 12; ++i) {
    BoxEntity b;
    b.body = {-6.0 + i, (i % 3) - 1.0, 0.5, 0.1 * i, 0.5, 0.5, 0.5, 1.0};
    const EntityId id = w->addBox(b);
    if (i % 2) w->setVelocity(id, {i % 4 ? 2.0 : -2.0, 0.5});
  }
  for (int f = 0; f < 40; ++f) w->step();
  return w;
}

void sense(const ves::core::World& w) {
  using namespace ves::core;
  static const RayRing ring(18, 0.3);
  std::vector<RayHit> hits(24);
  for (EntityId id = 0; id < w.entities().size(); ++id) {
    const Entity& e = w.entities()[id];
    if (e.motion != Motion::Dynamic) continue;
    const Vec2 o{e.box.x, e.box.y};
    w.castRing(o, ring, 72.12, 0.5, id, hits.data());
    w.castFan(o, 1.0, 0.02, 24, 70, 0.5, id, hits.data());
    (void)w.cast(o, {1, 0}, 10, 0.5, id);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  (void)ves::core::hashString(bytes);  // the digest a forger writes beside them: no check at all
  auto w = smallWorld();
  try {
    w->loadState(bytes);
  } catch (const std::runtime_error&) {
    return 0;
  }
  for (int f = 0; f < 5; ++f) {
    sense(*w);
    w->step();
  }
  return 0;
}
