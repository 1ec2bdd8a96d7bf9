#pragma once
// For world plugins: seeded placement of non-overlapping discs in a rectangle, as ARGoS's
// <distribute> with max_trials: each disc is drawn uniformly until it clears
// every disc placed before it, or placement fails.
#include <cstddef>
#include <unordered_map>
#include <vector>

#include "ves/core/rng.h"
#include "ves/core/vec2.h"

namespace ves::plugin {

class Scatter {
 public:
  // Discs up to maxRadius, kept inside [minX, maxX] x [minY, maxY] by their radius.
  Scatter(double minX, double minY, double maxX, double maxY, double maxRadius);

  // A centre for a disc of this radius clear of every earlier one; false when
  // `trials` draws all collided.
  bool place(core::Rng& rng, double radius, int trials, core::Vec2& out);
  // The same, drawn inside [x0, x1] x [y0, y1] (a group's <place region>)
  // within the rectangle.
  bool placeIn(core::Rng& rng, double radius, int trials, double x0, double y0, double x1, double y1, core::Vec2& out);
  // A disc placed by hand (a <pose>): later ones keep clear of it.
  void reserve(core::Vec2 centre, double radius);

 private:
  struct Disc { core::Vec2 c; double r; };
  bool clear(core::Vec2 p, double radius) const;
  long long key(int cx, int cy) const { return static_cast<long long>(cx) * 1'000'003LL + cy; }
  int cell(double v, double lo) const { return static_cast<int>((v - lo) / cell_); }

  double minX_, minY_, maxX_, maxY_, cell_;
  std::vector<Disc> discs_;
  std::unordered_map<long long, std::vector<std::size_t>> buckets_;
};

}  // namespace ves::plugin
