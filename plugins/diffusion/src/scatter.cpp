#include "scatter.h"

#include <algorithm>

namespace ves::plugins::diffusion {

Scatter::Scatter(double minX, double minY, double maxX, double maxY, double maxRadius)
    : minX_(minX), minY_(minY), maxX_(maxX), maxY_(maxY), cell_(std::max(2 * maxRadius, 1e-3)) {}

bool Scatter::place(core::Rng& rng, double radius, int trials, core::Vec2& out) {
  for (int t = 0; t < trials; ++t) {
    const core::Vec2 p{rng.uniform(minX_ + radius, maxX_ - radius), rng.uniform(minY_ + radius, maxY_ - radius)};
    // Any disc that overlaps this one has its centre within two cells.
    const int cx = cell(p.x, minX_), cy = cell(p.y, minY_);
    bool clear = true;
    for (int y = cy - 1; y <= cy + 1 && clear; ++y)
      for (int x = cx - 1; x <= cx + 1 && clear; ++x) {
        auto it = buckets_.find(key(x, y));
        if (it == buckets_.end()) continue;
        for (std::size_t i : it->second) {
          const Disc& d = discs_[i];
          const double gap = d.r + radius;
          if ((d.c - p).length() < gap) {
            clear = false;
            break;
          }
        }
      }
    if (!clear) continue;
    buckets_[key(cx, cy)].push_back(discs_.size());
    discs_.push_back({p, radius});
    out = p;
    return true;
  }
  return false;
}

}  // namespace ves::plugins::diffusion
