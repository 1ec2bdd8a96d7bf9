#include "ves/core/ray_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ves::core {
namespace {

// atan2 to within 1e-5 rad, several times faster than std::atan2.
double fastAtan2(double y, double x) {
  constexpr double pi = 3.141592653589793, halfPi = pi / 2;
  const double ax = std::fabs(x), ay = std::fabs(y);
  if (ax == 0 && ay == 0) return 0;
  const double a = std::min(ax, ay) / std::max(ax, ay);
  const double s = a * a;
  // Minimax polynomial for atan on [0, 1].
  double r = ((((((-0.0040540580 * s + 0.0218612288) * s - 0.0559098861) * s + 0.0964200441) * s - 0.1390853351) * s +
              0.1994653599) * s - 0.3332985605) * s * a + a;
  if (ay > ax) r = halfPi - r;
  if (x < 0) r = pi - r;
  return y < 0 ? -r : r;
}

// std::floor and std::ceil are library calls on baseline x86-64.
inline int floorInt(double x) {
  const int i = static_cast<int>(x);
  return i - (x < i);
}
inline int ceilInt(double x) {
  const int i = static_cast<int>(x);
  return i + (x > i);
}

}  // namespace

namespace {

// The slab test in the box's own frame. inv = 1/direction per axis (inf for 0).
inline double slabDistance(double lox, double loy, double ldx, double ldy, double invx, double invy, double hx, double hy,
                           double maxDistance) {
  double t0 = 0, t1 = maxDistance;
  if (ldx == 0) {
    if (lox < -hx || lox > hx) return -1;
  } else {
    double a = (-hx - lox) * invx, c = (hx - lox) * invx;
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a);
    t1 = std::min(t1, c);
    if (t0 > t1) return -1;
  }
  if (ldy == 0) {
    if (loy < -hy || loy > hy) return -1;
  } else {
    double a = (-hy - loy) * invy, c = (hy - loy) * invy;
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a);
    t1 = std::min(t1, c);
    if (t0 > t1) return -1;
  }
  return t0;
}

// Precomputed per ray: most boxes are upright (walls, the structure, agents),
// and for them the test needs no rotation and no division. Plain doubles, so
// an array of them costs nothing to declare.
struct Ray {
  double ox, oy, dx, dy, ix, iy;
};

inline Ray makeRay(Vec2 o, Vec2 d) { return {o.x, o.y, d.x, d.y, d.x != 0 ? 1 / d.x : 0, d.y != 0 ? 1 / d.y : 0}; }

inline double distanceTo(const Footprint& b, const Ray& r, double maxDistance, double height) {
  if (height < b.z0 || height > b.z1) return -1;
  const double px = r.ox - b.x, py = r.oy - b.y;
  if (b.sinYaw == 0 && b.cosYaw == 1) return slabDistance(px, py, r.dx, r.dy, r.ix, r.iy, b.hx, b.hy, maxDistance);
  const double lox = b.cosYaw * px + b.sinYaw * py, loy = -b.sinYaw * px + b.cosYaw * py;
  const double ldx = b.cosYaw * r.dx + b.sinYaw * r.dy, ldy = -b.sinYaw * r.dx + b.cosYaw * r.dy;
  return slabDistance(lox, loy, ldx, ldy, ldx != 0 ? 1 / ldx : 0, ldy != 0 ? 1 / ldy : 0, b.hx, b.hy, maxDistance);
}

}  // namespace

double rayBoxDistance(const Footprint& b, Vec2 o, Vec2 d, double maxDistance, double height) {
  return distanceTo(b, makeRay(o, d), maxDistance, height);
}

RayGrid::RayGrid(double minX, double minY, double maxX, double maxY, double cellSize)
    : minX_(minX), minY_(minY), cell_(cellSize), inv_(1.0 / cellSize) {
  nx_ = std::max(1, static_cast<int>(std::ceil((maxX - minX) * inv_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((maxY - minY) * inv_)));
  cells_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
}

void RayGrid::cellRange(double minX, double minY, double maxX, double maxY, int& x0, int& y0, int& x1,
                        int& y1) const {
  auto clampX = [&](double v) { return std::clamp(floorInt((v - minX_) * inv_), 0, nx_ - 1); };
  auto clampY = [&](double v) { return std::clamp(floorInt((v - minY_) * inv_), 0, ny_ - 1); };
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
  listed_.push_back(id);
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
    for (EntityId id : cells_[static_cast<std::size_t>(cy * nx_ + cx)]) {
      if (id == ignoreA || id == ignoreB) continue;
      double t = distanceTo(store[id].box, ray, std::min(maxDistance, bestT), height);
      if (t >= 0 && t < bestT) {
        bestT = t;
        best.entity = id;
      }
    }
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

void RayGrid::castRing(const EntityStore& store, Vec2 o, std::span<const Vec2> dirs, double phase, double maxDistance,
                       double height, EntityId ignore, RayHit* out) const {
  constexpr double twoPi = 6.283185307179586;
  const int n = static_cast<int>(dirs.size());
  const double invStep = n / twoPi;
  for (int k = 0; k < n; ++k) {
    out[k] = RayHit{};
    out[k].distance = std::numeric_limits<double>::infinity();
  }
  Ray local[64];
  std::vector<Ray> many(n > 64 ? static_cast<std::size_t>(n) : 0);
  Ray* rays = n > 64 ? many.data() : local;
  for (int k = 0; k < n; ++k) rays[k] = makeRay(o, dirs[static_cast<std::size_t>(k)]);
  auto test = [&](EntityId id, int k) {
    if (k < 0) k += n;  // ranges come within one turn of [0, n)
    else if (k >= n) k -= n;
    const double t = distanceTo(store[id].box, rays[k], std::min(maxDistance, out[k].distance), height);
    if (t >= 0 && t < out[k].distance) {
      out[k].distance = t;
      out[k].entity = id;
    }
  };
  auto testRange = [&](EntityId id, double from, double to) {  // angles relative to phase
    const int k0 = ceilInt(from * invStep);
    const int k1 = floorInt(to * invStep);
    for (int k = k0; k <= k1 && k - k0 < n; ++k) test(id, k);
  };
  constexpr double kSlack = 2e-3;  // covers fastAtan2's error with room to spare
  const double spanX = nx_ * cell_, spanY = ny_ * cell_;
  const bool reachesAll = maxDistance * maxDistance >= spanX * spanX + spanY * spanY;
  for (EntityId id : listed_) {
    if (id == ignore) continue;
    const Footprint& b = store[id].box;
    if (height < b.z0 || height > b.z1) continue;
    const Vec2 v{b.x - o.x, b.y - o.y};
    const double r2 = b.hx * b.hx + b.hy * b.hy;  // bounding circle, squared
    const double d2 = v.lengthSquared();
    if (!reachesAll) {
      const double reach = maxDistance + std::sqrt(r2);
      if (d2 > reach * reach) continue;
    }
    if (d2 <= r2 && b.contains(o.x, o.y)) {  // every ray starts inside it
      for (int k = 0; k < n; ++k) test(id, k);
      continue;
    }
    double centre = fastAtan2(v.y, v.x) - phase;  // into [0, 2pi): ranges then stay within a turn of [0, n)
    while (centre < 0) centre += twoPi;
    while (centre >= twoPi) centre -= twoPi;
    if (r2 < 0.25 * d2) {
      // Small and far: the rays within the circle's angular half-width;
      // asin(x) <= 1.05 x for x <= 0.5.
      const double half = 1.05 * std::sqrt(r2 / d2) + kSlack;
      testRange(id, centre - half, centre + half);
      continue;
    }
    // Large or near (walls): the exact angular span of the corners; a convex
    // box seen from outside spans less than half a turn.
    double lo = 0, hi = 0;
    for (int c = 0; c < 4; ++c) {
      const double sx = (c & 1) ? b.hx : -b.hx, sy = (c & 2) ? b.hy : -b.hy;
      const Vec2 w{b.x + b.cosYaw * sx - b.sinYaw * sy - o.x, b.y + b.sinYaw * sx + b.cosYaw * sy - o.y};
      const double a = fastAtan2(v.cross(w), v.dot(w));
      lo = std::min(lo, a);
      hi = std::max(hi, a);
    }
    testRange(id, centre + lo - kSlack, centre + hi + kSlack);
  }
  for (int k = 0; k < n; ++k) {
    if (out[k].entity == kNoEntity) out[k].distance = 0;
    else out[k].point = o + dirs[static_cast<std::size_t>(k)] * out[k].distance;
  }
}

}  // namespace ves::core
