#pragma once
// Random, seeded placement of free blocks and agents: inside the arena, away
// from the walls and the structure's footprint, apart from each other.
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "ves/core/rng.h"
#include "ves/core/vec2.h"
#include "ves/open/scenario.h"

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
  // The same, drawn inside [x0, x1] x [y0, y1] (a group's <place region>)
  // intersected with the placement area.
  core::Vec2 nextIn(core::Rng& rng, double x0, double y0, double x1, double y1, const char* what, int index);
  // The 2008 plugin's draw instead of a uniform one: each coordinate
  // sign * (0.5 k - 5) with k uniform in 0..51 and a fair sign (a 0.5 ft grid
  // within +-20.5 ft, the band |c| < 5 drawn twice as often), redrawn while in
  // the keep-out square or within `spacing` of an earlier position on both
  // axes (REFERENCE §2b). The arena and keep-out must hold that grid.
  core::Vec2 next2008(core::Rng& rng, const char* what, int index);
  // Why next2008 cannot serve a world, or "": its grid (+-20.5 ft) must fit the
  // arena's narrower half-side, and the shape (its farthest edge from the seed)
  // stay inside the keep-out square; `piece` is the larger half-size of a block or agent.
  static std::string why2008CannotHold(double narrowerHalfSide, double shapeReach, double piece);
  static constexpr double k2008Reach = 20.5, k2008KeepOut = 5.1;  // ft, REFERENCE §2b
  void reserve(core::Vec2 p);

 private:
  // Earlier positions bucketed by cells of `spacing`: a clash can only come
  // from the 3 x 3 cells around, so the same positions are accepted as by a
  // test against every earlier one, at any count.
  long long cellOf(core::Vec2 p, int dx, int dy) const;
  bool clearOf(core::Vec2 p) const;  // outside the keep-out and apart from every earlier position
  double minX_, minY_, maxX_, maxY_;
  Keepout keepout_;
  double spacing_;
  std::vector<core::Vec2> taken_;
  std::unordered_map<long long, std::vector<std::size_t>> buckets_;
};

// Every agent's start, by agent index across the scenario's groups: a group's
// <pose>s first (reserved, so agents drawn at random keep clear of them), then
// in group order a <place region>'s draws or the world's own (next2008 when
// `use2008`), all from `rng`.
std::vector<core::Vec2> agentSpots(const open::Scenario& s, Placement& place, core::Rng& rng, bool use2008);

}  // namespace ves::plugins::construction
