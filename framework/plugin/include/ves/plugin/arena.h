#pragma once
// A walled rectangular arena, as world plugins build one: the inner faces of
// four static walls on x = +-width/2 and y = +-depth/2, and the ray grid over
// arena and walls. One place for what every such world needs, its limit too.
#include <array>
#include <string>

#include "ves/core/world.h"
#include "ves/open/origin.h"

namespace ves::plugin {

struct Arena {
  double width = 51, depth = 51;  // inside the walls
  double wallHeight = 51, wallThickness = 1, friction = 0.5;
  core::Colour colour{0.55f, 0.55f, 0.6f, 0.35f};  // translucent, so pictures see through them
  std::string unit = "ft";  // for messages
};

// The grid covers arena and walls with cells of cellSize. The grid's cells
// are allocated up front, so more than 16M of them is refused (open::DocumentError at `at`).
core::WorldConfig arenaConfig(const Arena& arena, double cellSize, const open::Origin& at);

// East, west, north and south walls, in that order.
std::array<core::EntityId, 4> addArenaWalls(core::World& world, const Arena& arena);

}  // namespace ves::plugin
