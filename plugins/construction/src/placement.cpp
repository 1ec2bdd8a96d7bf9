#include "placement.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "ves/open/xml_writer.h"

namespace ves::plugins::construction {

long long Placement::cellOf(core::Vec2 p, int dx, int dy) const {
  const long long cx = static_cast<long long>(std::floor((p.x - minX_) / spacing_)) + dx;
  const long long cy = static_cast<long long>(std::floor((p.y - minY_) / spacing_)) + dy;
  return cx * 4'000'037LL + cy;
}

void Placement::reserve(core::Vec2 p) {
  buckets_[cellOf(p, 0, 0)].push_back(taken_.size());
  taken_.push_back(p);
}

bool Placement::clearOf(core::Vec2 p) const {
  if (p.x > keepout_.minX && p.x < keepout_.maxX && p.y > keepout_.minY && p.y < keepout_.maxY) return false;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      auto it = buckets_.find(cellOf(p, dx, dy));
      if (it == buckets_.end()) continue;
      for (std::size_t i : it->second) {
        const core::Vec2 q = taken_[i];
        // Boxes are upright at placement, so they are apart when either axis gap is.
        if (std::fabs(p.x - q.x) < spacing_ && std::fabs(p.y - q.y) < spacing_) return false;
      }
    }
  return true;
}

namespace {
[[noreturn]] void crowded(const char* what, int index) {
  throw std::runtime_error(std::string("cannot place ") + what + " " + std::to_string(index) +
                           ": the arena is too crowded for the requested blocks and agents");
}
}  // namespace

core::Vec2 Placement::nextIn(core::Rng& rng, double x0, double y0, double x1, double y1, const char* what, int index) {
  x0 = std::max(x0, minX_), y0 = std::max(y0, minY_), x1 = std::min(x1, maxX_), y1 = std::min(y1, maxY_);
  if (x0 < x1 && y0 < y1)
    for (int attempt = 0; attempt < 20000; ++attempt) {
      core::Vec2 p{rng.uniform(x0, x1), rng.uniform(y0, y1)};
      if (!clearOf(p)) continue;
      reserve(p);
      return p;
    }
  throw std::runtime_error(std::string("cannot place ") + what + " " + std::to_string(index) +
                           " in its <place region>: too small or too crowded (agents keep off the walls, the structure's "
                           "footprint and each other)");
}

core::Vec2 Placement::next(core::Rng& rng, const char* what, int index) {
  for (int attempt = 0; attempt < 20000; ++attempt) {
    core::Vec2 p{rng.uniform(minX_, maxX_), rng.uniform(minY_, maxY_)};
    if (!clearOf(p)) continue;
    reserve(p);
    return p;
  }
  crowded(what, index);
}

std::string Placement::why2008CannotHold(double narrowerHalfSide, double shapeReach, double piece) {
  const auto ft = [](double v) { return open::formatDouble(v); };
  if (narrowerHalfSide - k2008Reach - piece < 0.5)
    return "places within +-20.5 ft of the seed: the arena must be at least " + ft(2 * (k2008Reach + piece + 0.5)) + " ft across";
  if (shapeReach > k2008KeepOut - piece)
    return "keeps only the +-5.1 ft square round the seed free: the shape reaches " + ft(shapeReach) + " ft from it";
  return "";
}

core::Vec2 Placement::next2008(core::Rng& rng, const char* what, int index) {
  auto coordinate = [&rng] {
    const double magnitude = 0.5 * static_cast<double>(rng.below(52)) - 5.0;
    return rng.below(2) ? magnitude : -magnitude;
  };
  for (int attempt = 0; attempt < 20000; ++attempt) {
    const double x = coordinate();
    const core::Vec2 p{x, coordinate()};
    if (!clearOf(p)) continue;
    reserve(p);
    return p;
  }
  crowded(what, index);
}

std::vector<core::Vec2> agentSpots(const open::Scenario& s, Placement& place, core::Rng& rng, bool use2008) {
  std::vector<core::Vec2> spots(static_cast<std::size_t>(s.agentCount()));
  for (int pass = 0; pass < 2; ++pass)
    for (int first = 0; const open::AgentSettings& g : s.groups) {
      for (int j = 0; j < g.count; ++j) {
        const int i = first + j;
        core::Vec2& at = spots[static_cast<std::size_t>(i)];
        if (!g.poses.empty() && pass == 0) {
          const open::AgentPose& pose = g.poses[static_cast<std::size_t>(j)];
          place.reserve(at = {pose.x, pose.y});
        } else if (g.poses.empty() && pass == 1) {
          at = g.region ? place.nextIn(rng, g.region->minX, g.region->minY, g.region->maxX, g.region->maxY, "agent", i)
               : use2008 ? place.next2008(rng, "agent", i)
                         : place.next(rng, "agent", i);
        }
      }
      first += g.count;
    }
  return spots;
}

}  // namespace ves::plugins::construction
