#include "ves/core/ray_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ves::core {

double rayBoxDistance(const Footprint& b, Vec2 o, Vec2 d, double maxDistance, double height) {
  if (height < b.z0 || height > b.z1) return -1;
  const double px = o.x - b.x, py = o.y - b.y;
  // Into the box's frame (rotation by -yaw).
  const double lox = b.cosYaw * px + b.sinYaw * py;
  const double loy = -b.sinYaw * px + b.cosYaw * py;
  const double ldx = b.cosYaw * d.x + b.sinYaw * d.y;
  const double ldy = -b.sinYaw * d.x + b.cosYaw * d.y;
  double t0 = 0, t1 = maxDistance;
  auto slab = [&](double lo, double ld, double h) {
    if (std::fabs(ld) < 1e-15) return lo >= -h && lo <= h;
    double inv = 1.0 / ld;
    double a = (-h - lo) * inv, c = (h - lo) * inv;
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a);
    t1 = std::min(t1, c);
    return t0 <= t1;
  };
  if (!slab(lox, ldx, b.hx) || !slab(loy, ldy, b.hy)) return -1;
  return t0;
}

RayGrid::RayGrid(double minX, double minY, double maxX, double maxY, double cellSize)
    : minX_(minX), minY_(minY), cell_(cellSize), inv_(1.0 / cellSize) {
  nx_ = std::max(1, static_cast<int>(std::ceil((maxX - minX) * inv_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((maxY - minY) * inv_)));
  cells_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
}

void RayGrid::cellRange(double minX, double minY, double maxX, double maxY, int& x0, int& y0, int& x1,
                        int& y1) const {
  auto clampX = [&](double v) { return std::clamp(static_cast<int>(std::floor((v - minX_) * inv_)), 0, nx_ - 1); };
  auto clampY = [&](double v) { return std::clamp(static_cast<int>(std::floor((v - minY_) * inv_)), 0, ny_ - 1); };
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
    for (int cx = s.x0; cx <= s.x1; ++cx) cells_[static_cast<std::size_t>(cy * nx_ + cx)].push_back(id);
}

void RayGrid::erase(EntityId id, const Span& s) {
  for (int cy = s.y0; cy <= s.y1; ++cy)
    for (int cx = s.x0; cx <= s.x1; ++cx) {
      auto& v = cells_[static_cast<std::size_t>(cy * nx_ + cx)];
      auto it = std::find(v.begin(), v.end(), id);
      if (it != v.end()) {
        *it = v.back();
        v.pop_back();
      }
    }
}

void RayGrid::insert(EntityId id, const Footprint& box) {
  if (spans_.size() <= id) spans_.resize(id + 1);
  spans_[id] = spanOf(box);
  add(id, spans_[id]);
}

void RayGrid::update(EntityId id, const Footprint& box) {
  Span s = spanOf(box);
  Span& old = spans_[id];
  if (s.x0 == old.x0 && s.y0 == old.y0 && s.x1 == old.x1 && s.y1 == old.y1) return;
  erase(id, old);
  add(id, s);
  old = s;
}

void RayGrid::remove(EntityId id) {
  if (id >= spans_.size()) return;
  erase(id, spans_[id]);
  spans_[id] = Span{};
}

RayHit RayGrid::cast(const EntityStore& store, Vec2 o, Vec2 d, double maxDistance, double height,
                     EntityId ignoreA, EntityId ignoreB) const {
  RayHit best;
  double bestT = std::numeric_limits<double>::infinity();
  // Position in grid units.
  const double gx = (o.x - minX_) * inv_, gy = (o.y - minY_) * inv_;
  int cx = static_cast<int>(std::floor(gx)), cy = static_cast<int>(std::floor(gy));
  const int stepX = d.x > 0 ? 1 : (d.x < 0 ? -1 : 0);
  const int stepY = d.y > 0 ? 1 : (d.y < 0 ? -1 : 0);
  const double inf = std::numeric_limits<double>::infinity();
  const double tDeltaX = stepX ? cell_ / std::fabs(d.x) : inf;
  const double tDeltaY = stepY ? cell_ / std::fabs(d.y) : inf;
  double tMaxX = stepX > 0 ? (std::floor(gx) + 1 - gx) * cell_ / d.x
                           : (stepX < 0 ? (gx - std::floor(gx)) * cell_ / -d.x : inf);
  double tMaxY = stepY > 0 ? (std::floor(gy) + 1 - gy) * cell_ / d.y
                           : (stepY < 0 ? (gy - std::floor(gy)) * cell_ / -d.y : inf);
  double tCell = 0;  // distance at which the ray entered the current cell
  while (tCell <= maxDistance) {
    if (cx >= 0 && cy >= 0 && cx < nx_ && cy < ny_) {
      for (EntityId id : cells_[static_cast<std::size_t>(cy * nx_ + cx)]) {
        if (id == ignoreA || id == ignoreB) continue;
        double t = rayBoxDistance(store[id].box, o, d, std::min(maxDistance, bestT), height);
        if (t >= 0 && t < bestT) {
          bestT = t;
          best.entity = id;
        }
      }
    } else if ((cx < 0 && stepX <= 0) || (cy < 0 && stepY <= 0) || (cx >= nx_ && stepX >= 0) ||
               (cy >= ny_ && stepY >= 0)) {
      break;  // left the grid for good
    }
    const double tExit = std::min(tMaxX, tMaxY);
    if (bestT <= tExit) break;  // nothing further on can be nearer
    if (tMaxX < tMaxY) {
      tCell = tMaxX;
      tMaxX += tDeltaX;
      cx += stepX;
    } else {
      tCell = tMaxY;
      tMaxY += tDeltaY;
      cy += stepY;
    }
  }
  if (best.entity != kNoEntity) {
    best.distance = bestT;
    best.point = o + d * bestT;
  }
  return best;
}

}  // namespace ves::core
