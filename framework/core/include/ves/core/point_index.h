#pragma once
// Points on the floor (the robots that sent a message this frame, say) for
// "the nearest few within r of here" in O(log n + k) a question, whatever
// the range and however the points cluster: a k-d tree (nanoflann), rebuilt
// when the points move. Without it a medium asks every point of every
// listener, which is quadratic in the robots. Questions are const and may
// come from many threads at once; rebuild() may not run beside them.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "ves/core/vec2.h"

namespace ves::core {

struct Neighbour {
  std::uint32_t id = 0;  // the point's position in the span given to rebuild()
  double distance = 0;
};

class PointIndex {
 public:
  PointIndex();
  ~PointIndex();
  PointIndex(PointIndex&&) noexcept;
  PointIndex& operator=(PointIndex&&) noexcept;

  void rebuild(std::span<const Vec2> points);
  std::size_t size() const;

  // Into `out` (cleared first): up to `most` points within `range` of `p`
  // (distance <= range), nearest first, equally near ones by id.
  void nearest(Vec2 p, double range, std::size_t most, std::vector<Neighbour>& out) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace ves::core
