#include "placement.h"

#include <cmath>
#include <string>

namespace ves::plugins::construction {

core::Vec2 Placement::next(core::Rng& rng, const char* what, int index) {
  for (int attempt = 0; attempt < 20000; ++attempt) {
    core::Vec2 p{rng.uniform(minX_, maxX_), rng.uniform(minY_, maxY_)};
    if (p.x > keepout_.minX && p.x < keepout_.maxX && p.y > keepout_.minY && p.y < keepout_.maxY) continue;
    bool clear = true;
    for (core::Vec2 q : taken_)
      // Boxes are upright at placement, so they are apart when either axis gap is.
      if (std::fabs(p.x - q.x) < spacing_ && std::fabs(p.y - q.y) < spacing_) {
        clear = false;
        break;
      }
    if (!clear) continue;
    taken_.push_back(p);
    return p;
  }
  throw std::runtime_error(std::string("cannot place ") + what + " " + std::to_string(index) +
                           ": the arena is too crowded for the requested blocks and agents");
}

}  // namespace ves::plugins::construction
