#include "ves/plugin/start_spots.h"

#include <numbers>

#include "ves/open/document_error.h"

namespace ves::plugin {

std::vector<StartSpot> startSpots(const open::Scenario& s, Scatter& scatter, core::Rng& rng, int trials,
                                  const std::optional<StartRegion>& fallback) {
  for (const open::AgentSettings& g : s.groups)
    for (const open::AgentPose& pose : g.poses) scatter.reserve({pose.x, pose.y}, g.size / 2);
  std::vector<StartSpot> out;
  out.reserve(static_cast<std::size_t>(s.agentCount()));
  for (const open::AgentSettings& g : s.groups) {
    const double radius = g.size / 2;
    for (int j = 0; j < g.count; ++j) {
      const std::string who = "robot " + std::to_string(out.size());
      StartSpot spot;
      if (!g.poses.empty()) {
        const open::AgentPose& pose = g.poses[static_cast<std::size_t>(j)];
        spot = {{pose.x, pose.y}, pose.heading * std::numbers::pi / 180};
        out.push_back(spot);
        continue;
      }
      if (g.region) {
        if (!scatter.placeIn(rng, radius, trials, g.region->minX, g.region->minY, g.region->maxX, g.region->maxY, spot.at))
          throw open::DocumentError(g.region->origin.source, g.region->origin.line, g.region->origin.column,
                                    "cannot place " + who + " in its <place region> in " + std::to_string(trials) +
                                        " trials: too small or too crowded");
      } else if (fallback) {
        if (!scatter.placeIn(rng, radius, trials, fallback->x0, fallback->y0, fallback->x1, fallback->y1, spot.at))
          throw open::DocumentError(g.origin.source, g.origin.line, g.origin.column,
                                    "cannot place " + who + " in " + fallback->name + " in " + std::to_string(trials) +
                                        " trials: too small or too crowded");
      } else if (!scatter.place(rng, radius, trials, spot.at)) {
        const open::Origin& o = s.world.origin;
        throw open::DocumentError(o.source, o.line, o.column,
                                  "cannot place " + who + " in " + std::to_string(trials) + " trials: the arena is too crowded");
      }
      spot.yaw = rng.uniform(0, 2 * std::numbers::pi);
      out.push_back(spot);
    }
  }
  return out;
}

}  // namespace ves::plugin
