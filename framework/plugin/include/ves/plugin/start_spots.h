#pragma once
// Where each agent starts, for worlds that place their agents as ARGoS's
// <distribute> does: a group's <pose>s as given, the others drawn uniformly
// in the group's <place region> (else in the world's fallback region, else
// anywhere in the scatter's rectangle), never overlapping, heading uniform.
#include <optional>
#include <string>
#include <vector>

#include "ves/core/rng.h"
#include "ves/core/vec2.h"
#include "ves/open/scenario.h"
#include "ves/plugin/scatter.h"

namespace ves::plugin {

struct StartSpot {
  core::Vec2 at;
  double yaw = 0;  // rad
};

struct StartRegion {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  std::string name;  // for errors: "the nest"
};

// In agent order. Poses are reserved in `scatter` first, so drawn agents keep
// clear of them; each drawn agent takes its place, then its heading, from
// `rng`. Throws open::DocumentError at the region, group or world naming the
// agent ("robot 12") when `trials` draws all collide.
std::vector<StartSpot> startSpots(const open::Scenario& scenario, Scatter& scatter, core::Rng& rng, int trials,
                                  const std::optional<StartRegion>& fallback = std::nullopt);

}  // namespace ves::plugin
