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
#include "small_world.h"
#include "ves/core/world.h"

namespace {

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
  auto w = ves::fuzz::smallWorld();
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
