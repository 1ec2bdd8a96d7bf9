#pragma once
// The foraging world's own scenario elements (xml/schema/worlds/foraging.xsd):
// <nest region grey>, <food items radius region energy-per-item
// energy-per-walking-robot> and any number of <light x y z intensity colour>.
#include <cstdint>
#include <vector>

#include "site.h"
#include "ves/open/scenario.h"

namespace ves::plugins::foraging {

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
