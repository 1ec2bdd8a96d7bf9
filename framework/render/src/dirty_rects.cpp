#include "dirty_rects.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ves::render {

PixelRect PixelRect::joined(const PixelRect& o) const {
  if (empty()) return o;
  if (o.empty()) return *this;
  return {std::min(x0, o.x0), std::min(y0, o.y0), std::max(x1, o.x1), std::max(y1, o.y1)};
}

PixelRect PixelRect::around(double x0, double y0, double x1, double y1, double margin) {
  auto pixel = [](double v) { return static_cast<int>(std::clamp(v, -1e9, 1e9)); };
  return {pixel(std::floor(x0 - margin)), pixel(std::floor(y0 - margin)), pixel(std::ceil(x1 + margin)),
          pixel(std::ceil(y1 + margin))};
}

void DirtyRects::add(PixelRect r) {
  auto down = [&](int v) { return v >= 0 ? v / grain_ * grain_ : -((-v + grain_ - 1) / grain_) * grain_; };
  auto up = [&](int v) { return -down(-v); };
  r = {std::max(0, down(r.x0)), std::max(0, down(r.y0)), std::min(width_, up(r.x1)), std::min(height_, up(r.y1))};
  if (!r.empty()) rects_.push_back(r);
}

const std::vector<PixelRect>& DirtyRects::merged(int maxRects, long passPixels) {
  // Greedy: join the pair whose union adds the fewest pixels, while that is
  // within a pass's cost, the two overlap or touch (so the result has a
  // pixel between any two), or there are too many. A few dozen rectangles
  // a frame: quadratic is fine.
  auto cost = [](const PixelRect& a, const PixelRect& b) { return a.joined(b).area() - a.area() - b.area(); };
  while (rects_.size() > 1) {
    long best = std::numeric_limits<long>::max();
    std::size_t bi = 0, bj = 0;
    bool overlap = false;
    for (std::size_t i = 0; i < rects_.size() && !overlap; ++i)
      for (std::size_t j = i + 1; j < rects_.size(); ++j) {
        if (rects_[i].grown(1).meets(rects_[j])) {
          bi = i, bj = j, overlap = true;
          break;
        }
        const long c = cost(rects_[i], rects_[j]);
        if (c < best) best = c, bi = i, bj = j;
      }
    if (!overlap && best > passPixels && static_cast<int>(rects_.size()) <= maxRects) break;
    rects_[bi] = rects_[bi].joined(rects_[bj]);
    rects_.erase(rects_.begin() + static_cast<std::ptrdiff_t>(bj));
  }
  return rects_;
}

}  // namespace ves::render
