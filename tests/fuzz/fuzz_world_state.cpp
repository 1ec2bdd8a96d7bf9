// A checkpoint's kernel bytes (World::loadState: entities, grid lists, events,
// Bullet's state) into a small world of boxes, which then steps on: a
// damaged or crafted state may be refused (std::runtime_error), never crash.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "ves/core/world.h"

namespace {

// Walls, free boxes and movers, stepped a little so contacts exist.
std::unique_ptr<ves::core::World> smallWorld() {
  using namespace ves::core;
  WorldConfig c;
  c.minX = c.minY = -10;
  c.maxX = c.maxY = 10;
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

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto w = smallWorld();
  try {
    w->loadState(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const std::runtime_error&) {
    return 0;
  }
  for (int f = 0; f < 5; ++f) w->step();
  return 0;
}
