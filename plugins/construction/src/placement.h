#pragma once
// Random, seeded placement of free blocks and agents: inside the arena, away
// from the walls and the structure's footprint, apart from each other.
#include <stdexcept>
#include <vector>

#include "ves/core/rng.h"
#include "ves/core/vec2.h"

namespace ves::plugins::construction {

struct Keepout {
  double minX, minY, maxX, maxY;
};

class Placement {
 public:
  Placement(double minX, double minY, double maxX, double maxY, Keepout structure, double spacing)
      : minX_(minX), minY_(minY), maxX_(maxX), maxY_(maxY), keepout_(structure), spacing_(spacing) {}

  // Another position at least `spacing` (on both axes' larger gap) from every
  // earlier one. Throws std::runtime_error when the arena is too crowded.
  core::Vec2 next(core::Rng& rng, const char* what, int index);
  void reserve(core::Vec2 p) { taken_.push_back(p); }

 private:
  double minX_, minY_, maxX_, maxY_;
  Keepout keepout_;
  double spacing_;
  std::vector<core::Vec2> taken_;
};

}  // namespace ves::plugins::construction
