#include "ves/construction/build_order.h"

#include <deque>
#include <limits>

namespace ves::construction {

BuildOrder BuildOrder::fromShape(const Shape& shape) {
  BuildOrder o;
  o.owned_ = shape;
  const Shape& s = o.owned_;
  const auto n = static_cast<std::size_t>(s.boxCells());
  o.needs_.assign(n, {});
  o.count_.assign(n, 0);
  // Distances from the seed through shape cells.
  constexpr int kFar = std::numeric_limits<int>::max();
  std::vector<int> d(n, kFar);
  std::deque<Cell> q{Cell{0, 0}};
  d[static_cast<std::size_t>(s.index({0, 0}))] = 0;
  while (!q.empty()) {
    const Cell c = q.front();
    q.pop_front();
    for (Face f : kFaces) {
      const Cell m = c + offset(f);
      if (!s.contains(m) || d[static_cast<std::size_t>(s.index(m))] != kFar) continue;
      d[static_cast<std::size_t>(s.index(m))] = d[static_cast<std::size_t>(s.index(c))] + 1;
      q.push_back(m);
    }
  }
  auto dist = [&](Cell c) { return d[static_cast<std::size_t>(s.index(c))]; };
  // Each maximal run of shape cells along x, then along y: find its root (the
  // first cell at least distance), and make every other cell need its
  // neighbour toward the root.
  for (const Cell step : {Cell{1, 0}, Cell{0, 1}}) {
    for (Cell start : s.cells()) {
      if (s.contains(start - step)) continue;  // not the first cell of its run
      Cell root = start;
      for (Cell c = start; s.contains(c); c = c + step)
        if (dist(c) < dist(root)) root = c;
      for (Cell c = start; s.contains(c); c = c + step) {
        if (c == root) continue;
        const Cell toward = (step.x ? (c.x < root.x) : (c.y < root.y)) ? c + step : c - step;
        const auto i = static_cast<std::size_t>(s.index(c));
        o.needs_[i][o.count_[i]++] = toward;
      }
    }
  }
  // The needs must be free of cycles (Kahn's algorithm), and every cell but
  // the seed must need some neighbour (true by the choice of roots).
  std::vector<int> waiting(n, 0);
  std::vector<std::vector<int>> unlocks(n);
  for (Cell c : s.cells()) {
    const auto i = static_cast<std::size_t>(s.index(c));
    waiting[i] = o.count_[i];
    for (int k = 0; k < o.count_[i]; ++k) unlocks[static_cast<std::size_t>(s.index(o.needs_[i][static_cast<std::size_t>(k)]))].push_back(static_cast<int>(i));
    if (o.count_[i] == 0 && !(c == Cell{0, 0})) o.problem_ = "cell " + cellText(c) + " needs no neighbour and is not the seed";
  }
  std::deque<int> ready;
  for (Cell c : s.cells())
    if (waiting[static_cast<std::size_t>(s.index(c))] == 0) ready.push_back(s.index(c));
  std::size_t done = 0;
  while (!ready.empty()) {
    const int i = ready.front();
    ready.pop_front();
    ++done;
    for (int j : unlocks[static_cast<std::size_t>(i)])
      if (--waiting[static_cast<std::size_t>(j)] == 0) ready.push_back(j);
  }
  if (!o.problem_ && done != static_cast<std::size_t>(s.size()))
    for (Cell c : s.cells())
      if (waiting[static_cast<std::size_t>(s.index(c))] > 0) {
        o.problem_ = "cells from " + cellText(c) + " on need each other (no row-and-column order fills this shape)";
        break;
      }
  return o;
}

std::span<const Cell> BuildOrder::needs(Cell c) const {
  const int i = owned_.index(c);
  if (i < 0 || !owned_.contains(c)) return {};
  return {needs_[static_cast<std::size_t>(i)].data(), count_[static_cast<std::size_t>(i)]};
}

}  // namespace ves::construction
