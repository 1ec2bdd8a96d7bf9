#include "placement.h"

#include <cmath>
#include <string>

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

core::Vec2 Placement::next(core::Rng& rng, const char* what, int index) {
  for (int attempt = 0; attempt < 20000; ++attempt) {
    core::Vec2 p{rng.uniform(minX_, maxX_), rng.uniform(minY_, maxY_)};
    if (p.x > keepout_.minX && p.x < keepout_.maxX && p.y > keepout_.minY && p.y < keepout_.maxY) continue;
    bool clear = true;
    for (int dy = -1; dy <= 1 && clear; ++dy)
      for (int dx = -1; dx <= 1 && clear; ++dx) {
        auto it = buckets_.find(cellOf(p, dx, dy));
        if (it == buckets_.end()) continue;
        for (std::size_t i : it->second) {
          const core::Vec2 q = taken_[i];
          // Boxes are upright at placement, so they are apart when either axis gap is.
          if (std::fabs(p.x - q.x) < spacing_ && std::fabs(p.y - q.y) < spacing_) {
            clear = false;
            break;
          }
        }
      }
    if (!clear) continue;
    reserve(p);
    return p;
  }
  throw std::runtime_error(std::string("cannot place ") + what + " " + std::to_string(index) +
                           ": the arena is too crowded for the requested blocks and agents");
}

}  // namespace ves::plugins::construction
