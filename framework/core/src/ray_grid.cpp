#include "ves/core/ray_grid.h"

#include <algorithm>
#include <stdexcept>
#include <cmath>
#include <limits>
#include <span>

#include "ray_math.h"

namespace ves::core {
using namespace detail;

double rayBoxDistance(const Footprint& b, Vec2 o, Vec2 d, double maxDistance, double height) {
  return distanceTo(b, makeRay(o, d), maxDistance, height);
}

namespace {
std::atomic<std::uint64_t> nextSerial{1};  // 0: a view no grid built
}

RayGrid::RayGrid(double minX, double minY, double maxX, double maxY, double cellSize)
    : minX_(minX), minY_(minY), cell_(cellSize), inv_(1.0 / cellSize), serial_(nextSerial.fetch_add(1)) {
  nx_ = std::max(1, static_cast<int>(std::ceil((maxX - minX) * inv_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((maxY - minY) * inv_)));
  cells_ = CellLists(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
  occupied_.assign((cells_.size() + 63) / 64, 0);
}

void RayGrid::bind(EntityId id, const Footprint& box) {
  if (bounds_.size() <= id) bounds_.resize(id + 1);
  Bound& b = bounds_[id];
  constexpr float inf = std::numeric_limits<float>::infinity();
  // Rounded outward (and a little more for the radius), so a float test that
  // rejects is never wrong about the double one.
  b.x = static_cast<float>(box.x);
  b.y = static_cast<float>(box.y);
  b.r = std::nextafter(static_cast<float>(std::hypot(box.hx, box.hy) * (1 + 1e-5) + 1e-4), inf);
  b.z0 = std::nextafter(static_cast<float>(box.z0), -inf);
  b.z1 = std::nextafter(static_cast<float>(box.z1), inf);
}

void RayGrid::cellRange(double minX, double minY, double maxX, double maxY, int& x0, int& y0, int& x1,
                        int& y1) const {
  // Clamped before the conversion: a body flung far off (or a restored
  // state's) lies beyond what an int holds, and NaN goes to the first cell.
  auto cellOf = [](double g, int n) { return g > 0 ? (g < n ? floorInt(g) : n - 1) : 0; };
  auto clampX = [&](double v) { return cellOf((v - minX_) * inv_, nx_); };
  auto clampY = [&](double v) { return cellOf((v - minY_) * inv_, ny_); };
  x0 = clampX(minX);
  x1 = clampX(maxX);
  y0 = clampY(minY);
  y1 = clampY(maxY);
}

RayGrid::Span RayGrid::spanOf(const Footprint& box) const {
  double a, b, c, d;
  box.bounds(a, b, c, d);
  Span s;
  cellRange(a, b, c, d, s.x0, s.y0, s.x1, s.y1);
  return s;
}

void RayGrid::add(EntityId id, const Span& s) {
  for (int cy = s.y0; cy <= s.y1; ++cy)
    for (int cx = s.x0; cx <= s.x1; ++cx) {
      const auto c = static_cast<std::size_t>(cy * nx_ + cx);
      cells_.push(c, id);
      markCell(c);
    }
}

void RayGrid::erase(EntityId id, const Span& s) {
  for (int cy = s.y0; cy <= s.y1; ++cy)
    for (int cx = s.x0; cx <= s.x1; ++cx) {
      const auto c = static_cast<std::size_t>(cy * nx_ + cx);
      cells_.erase(c, id);
      markCell(c);
    }
}

void RayGrid::insert(EntityId id, const Footprint& box) {
  ++generation_;
  if (spans_.size() <= id) spans_.resize(id + 1);
  if (views_.size() <= id) views_.resize(id + 1);  // never while casts run: insertions are serial
  listed_.push_back(id);
  bind(id, box);
  spans_[id] = spanOf(box);
  add(id, spans_[id]);
}

std::vector<std::vector<EntityId>> RayGrid::cellLists() const {
  std::vector<std::vector<EntityId>> out(cells_.size());
  for (std::size_t c = 0; c < cells_.size(); ++c) out[c] = cells_.list(c);
  return out;
}

void RayGrid::restoreCells(const EntityStore& store, std::vector<std::vector<EntityId>> cells) {
  if (cells.size() != cells_.size()) throw std::runtime_error("the saved ray grid has another number of cells");
  for (const auto& list : cells)
    for (EntityId id : list)
      if (id >= spans_.size()) throw std::runtime_error("the saved ray grid lists an entity that does not exist");
  ++generation_;
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    cells_.assign(c, cells[c]);
    markCell(c);
  }
  for (EntityId id : listed_) {
    spans_[id] = spanOf(store[id].box);
    bind(id, store[id].box);
  }
}

void RayGrid::update(EntityId id, const Footprint& box) {
  ++generation_;
  bind(id, box);
  Span s = spanOf(box);
  Span& old = spans_[id];
  if (s.x0 == old.x0 && s.y0 == old.y0 && s.x1 == old.x1 && s.y1 == old.y1) return;
  erase(id, old);
  add(id, s);
  old = s;
}

bool RayGrid::moved(EntityId id, const Footprint& box) {
  bind(id, box);  // bounds_ already holds every listed id: no resize here
  const Span s = spanOf(box), &old = spans_[id];
  return !(s.x0 == old.x0 && s.y0 == old.y0 && s.x1 == old.x1 && s.y1 == old.y1);
}

void RayGrid::remove(EntityId id) {
  ++generation_;
  if (id >= spans_.size()) return;
  listed_.erase(std::remove(listed_.begin(), listed_.end(), id), listed_.end());
  erase(id, spans_[id]);
  spans_[id] = Span{};
}

RayHit RayGrid::cast(const EntityStore& store, Vec2 o, Vec2 d, double maxDistance, double height,
                     EntityId ignoreA, EntityId ignoreB) const {
  RayHit best;
  double bestT = std::numeric_limits<double>::infinity();
  // Clip the ray to the grid once, so the walk needs no bounds tests.
  const double x0 = minX_, y0 = minY_, x1 = minX_ + nx_ * cell_, y1 = minY_ + ny_ * cell_;
  double tIn = 0, tOut = maxDistance;
  auto clip = [&](double oc, double dc, double lo, double hi) {
    if (std::fabs(dc) < 1e-300) return oc >= lo && oc <= hi;
    double a = (lo - oc) / dc, b = (hi - oc) / dc;
    if (a > b) std::swap(a, b);
    tIn = std::max(tIn, a);
    tOut = std::min(tOut, b);
    return tIn <= tOut;
  };
  if (!clip(o.x, d.x, x0, x1) || !clip(o.y, d.y, y0, y1)) return best;
  const Vec2 s = o + d * tIn;  // where the walk starts, inside the grid
  const double gx = (s.x - minX_) * inv_, gy = (s.y - minY_) * inv_;
  int cx = std::clamp(floorInt(gx), 0, nx_ - 1);
  int cy = std::clamp(floorInt(gy), 0, ny_ - 1);
  const int stepX = d.x > 0 ? 1 : (d.x < 0 ? -1 : 0);
  const int stepY = d.y > 0 ? 1 : (d.y < 0 ? -1 : 0);
  const double inf = std::numeric_limits<double>::infinity();
  const double tDeltaX = stepX ? cell_ / std::fabs(d.x) : inf;
  const double tDeltaY = stepY ? cell_ / std::fabs(d.y) : inf;
  double tMaxX = stepX > 0 ? tIn + (cx + 1 - gx) * cell_ / d.x : (stepX < 0 ? tIn + (gx - cx) * cell_ / -d.x : inf);
  double tMaxY = stepY > 0 ? tIn + (cy + 1 - gy) * cell_ / d.y : (stepY < 0 ? tIn + (gy - cy) * cell_ / -d.y : inf);
  const Ray ray = makeRay(o, d);
  while (true) {
    const auto cell = static_cast<std::size_t>(cy * nx_ + cx);
    if (occupied(cell)) cells_.each(cell, [&](EntityId id) {
      if (id == ignoreA || id == ignoreB) return;
      // Cheap rejections first, on the compact bounds: the wrong height, or a
      // bounding circle the ray's line passes by or that lies behind or beyond it.
      const Bound& q = bounds_[id];
      if (height < q.z0 || height > q.z1) return;
      const double limit = std::min(maxDistance, bestT);
      const double px = double(q.x) - o.x, py = double(q.y) - o.y, r = q.r;
      const double along = px * d.x + py * d.y, across = px * d.y - py * d.x;
      if (std::fabs(across) > r || along < -r || along > limit + r) return;
      double t = distanceTo(store[id].box, ray, limit, height);
      if (t >= 0 && t < bestT) {
        bestT = t;
        best.entity = id;
      }
    });
    const double tExit = std::min(tMaxX, tMaxY);
    if (bestT <= tExit || tExit > tOut) break;  // nothing further on can be nearer, or the ray ends
    if (tMaxX < tMaxY) {
      tMaxX += tDeltaX;
      cx += stepX;
      if (cx < 0 || cx >= nx_) break;
    } else {
      tMaxY += tDeltaY;
      cy += stepY;
      if (cy < 0 || cy >= ny_) break;
    }
  }
  if (best.entity != kNoEntity) {
    best.distance = bestT;
    best.point = o + d * bestT;
  }
  return best;
}

bool RayGrid::reachesAll(double maxDistance) const {
  const double spanX = nx_ * cell_, spanY = ny_ * cell_;
  return maxDistance * maxDistance >= spanX * spanX + spanY * spanY;
}

}  // namespace ves::core
