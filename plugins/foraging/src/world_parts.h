#pragma once
// The foraging world's own scenario elements (xml/schema/worlds/foraging.xsd):
// <nest region grey>, <food items radius region energy-per-item
// energy-per-walking-robot> and any number of <light x y z intensity colour>.
#include <cstdint>
#include <vector>

#include "site.h"
#include "ves/open/scenario.h"

namespace ves::plugins::foraging {

// Bounds a scenario may not pass, each with its reason in the refusal.
inline constexpr double kMostItems = 100'000;
inline constexpr double kMostEnergy = 1'000'000;
inline constexpr std::size_t kMostLights = 1'000;

// Energy never wraps: past the 64-bit range it stays at the end reached.
inline std::int64_t addEnergy(std::int64_t energy, std::int64_t change) {
  std::int64_t out = 0;
  if (__builtin_add_overflow(energy, change, &out)) return change > 0 ? INT64_MAX : INT64_MIN;
  return out;
}

struct Region {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool contains(core::Vec2 p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
};

struct FoodSpec {
  int items = 15;
  double radius = 0.1;
  Region region;
  std::int64_t energyPerItem = 1000, energyPerWalkingRobot = 1;
};

struct WorldParts {
  Region nest;
  double nestGrey = 128.0 / 255;  // ARGoS's GRAY50 as its ground sensor reads it
  FoodSpec food;
  std::vector<Light> lights;
};

// Read and checked against the arena (x0 y0 x1 y1 inside the walls); errors
// name the element's file, line and column.
WorldParts readParts(const open::Scenario& s, const Region& arena);

}  // namespace ves::plugins::foraging
