#pragma once
// The parts of a picture that changed since the last one, as few disjoint
// pixel rectangles: what an incremental frame clears, redraws and resolves.
// Each rectangle costs a pass over the scene, so rectangles close together
// are merged while merging adds fewer pixels than a pass costs.
#include <vector>

namespace ves::render {

// Pixels [x0, x1) x [y0, y1), y from the bottom.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  long area() const { return empty() ? 0 : long(x1 - x0) * long(y1 - y0); }
  bool meets(const PixelRect& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  PixelRect grown(int by) const { return {x0 - by, y0 - by, x1 + by, y1 + by}; }
  // The whole pixels a span of fractional pixel coordinates touches, and
  // `margin` more on every side (coordinates far off the picture are held
  // at a billion pixels, so they stay ints).
  static PixelRect around(double x0, double y0, double x1, double y1, double margin);
  PixelRect joined(const PixelRect& o) const;
  bool operator==(const PixelRect&) const = default;
};

class DirtyRects {
 public:
  // The picture is width x height pixels; rectangles are snapped outward to
  // multiples of `grain` (a supersampled picture's factor) and clipped.
  DirtyRects(int width, int height, int grain = 1) : width_(width), height_(height), grain_(grain) {}
  void clear() { rects_.clear(); }
  void add(PixelRect r);
  void addWhole() { add({0, 0, width_, height_}); }
  // Rectangles covering everything added, at most maxRects of them, each a
  // pixel clear of the others (see ScissorPasses::set); two are merged
  // while that adds no more than passPixels pixels.
  const std::vector<PixelRect>& merged(int maxRects, long passPixels);
  const std::vector<PixelRect>& rects() const { return rects_; }
  PixelRect whole() const { return {0, 0, width_, height_}; }

 private:
  int width_, height_, grain_;
  std::vector<PixelRect> rects_;
};

}  // namespace ves::render
