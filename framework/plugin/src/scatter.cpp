#include "ves/plugin/scatter.h"

#include <algorithm>

namespace ves::plugin {

Scatter::Scatter(double minX, double minY, double maxX, double maxY, double maxRadius)
    : minX_(minX), minY_(minY), maxX_(maxX), maxY_(maxY), cell_(std::max(2 * maxRadius, 1e-3)) {}

bool Scatter::clear(core::Vec2 p, double radius) const {
  // Any disc that overlaps this one has its centre within two cells.
  const int cx = cell(p.x, minX_), cy = cell(p.y, minY_);
  for (int y = cy - 1; y <= cy + 1; ++y)
    for (int x = cx - 1; x <= cx + 1; ++x) {
      auto it = buckets_.find(key(x, y));
      if (it == buckets_.end()) continue;
      for (std::size_t i : it->second) {
        const Disc& d = discs_[i];
        if ((d.c - p).length() < d.r + radius) return false;
      }
    }
  return true;
}

void Scatter::reserve(core::Vec2 centre, double radius) {
  buckets_[key(cell(centre.x, minX_), cell(centre.y, minY_))].push_back(discs_.size());
  discs_.push_back({centre, radius});
}

bool Scatter::place(core::Rng& rng, double radius, int trials, core::Vec2& out) {
  return placeIn(rng, radius, trials, minX_, minY_, maxX_, maxY_, out);
}

bool Scatter::placeIn(core::Rng& rng, double radius, int trials, double x0, double y0, double x1, double y1, core::Vec2& out) {
  x0 = std::max(x0, minX_) + radius, y0 = std::max(y0, minY_) + radius;
  x1 = std::min(x1, maxX_) - radius, y1 = std::min(y1, maxY_) - radius;
  if (x0 > x1 || y0 > y1) return false;
  for (int t = 0; t < trials; ++t) {
    const core::Vec2 p{rng.uniform(x0, x1), rng.uniform(y0, y1)};
    if (!clear(p, radius)) continue;
    reserve(p, radius);
    out = p;
    return true;
  }
  return false;
}

}  // namespace ves::plugin
