#pragma once
// The world the kernel-state targets load bytes into: walls, free boxes and
// movers, stepped a little so contacts exist (fuzz_world_state,
// fuzz_checkpoint_core; their corpus states were saved from it).
#include <memory>

#include "ves/core/world.h"

namespace ves::fuzz {

inline std::unique_ptr<core::World> smallWorld() {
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

}  // namespace ves::fuzz
