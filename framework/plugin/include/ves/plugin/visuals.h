#pragma once
// What a world wants drawn besides its entities, as plain data: floor tiles,
// markers, line overlays. framework/render draws it; nothing here knows OSG.
#include <string>
#include <string_view>
#include <vector>

#include "ves/core/entity.h"
#include "ves/core/vec2.h"

namespace ves::plugin {

struct VisualQuad {  // a flat rectangle at height z (floor shading, markers)
  core::Vec2 centre, half;
  double z = 0;
  core::Colour colour;
};

struct VisualSegment {  // a line from a to b at height z
  core::Vec2 a, b;
  double z = 0;
  core::Colour colour;
};

// What an entity is to pictures, as its world says: walls are drawn as a
// low rim (so the arena's inside shows from any camera), a carried thing a
// little smaller than it is (so its carrier shows under it).
enum class EntityRole : unsigned char { plain, wall, carried };

// An overlay a world draws on request (--overlay NAME): its name and what it shows.
struct VisualOverlay {
  std::string name, doc;
};

struct VisualRequest {
  std::vector<std::string> overlays;  // of the world's overlays(), those asked for
  bool wants(std::string_view name) const {
    for (const std::string& o : overlays)
      if (o == name) return true;
    return false;
  }
};

struct VisualLegendEntry {  // a colour the world gives its things, and its name
  std::string name;
  core::Colour colour;
};

struct Visuals {
  std::vector<VisualQuad> quads;
  std::vector<VisualSegment> segments;
  std::vector<VisualLegendEntry> legend;  // e.g. "free block" white, "structure" dark grey
  std::string unit;                       // the world's length unit, for scale bars ("ft", "m")
};

}  // namespace ves::plugin
