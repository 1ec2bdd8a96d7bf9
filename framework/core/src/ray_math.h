#pragma once
// Ray/box arithmetic shared by the grid walk and the fan casts (private to ves_core).
#include <algorithm>
#include <cmath>

#include "ves/core/entity.h"
#include "ves/core/vec2.h"

namespace ves::core::detail {

// atan2 to within 1e-5 rad, several times faster than std::atan2.
inline double fastAtan2(double y, double x) {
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

// An angle in [0, 2pi). Beyond what an int holds the quotient's conversion
// would be undefined (a phase of 1e16 rad gave ray indices past the ring), so
// such angles take the exact, slower fmod; the usual ones keep the formula
// every recorded result was made with.
inline double turnOf(double a) {
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  if (std::fabs(a) < 1e9) return a - kTwoPi * floorInt(a * (1 / kTwoPi));
  if (!std::isfinite(a)) return 0;
  const double r = std::fmod(a, kTwoPi);
  return r < 0 ? r + kTwoPi : r;
}

// Narrows [t0, t1] to where the ray is within [-h, h] along one axis of the
// box's frame; false once nothing is left. inv = 1/d (unused when d is 0).
inline bool clipSlab(double o, double d, double inv, double h, double& t0, double& t1) {
  if (d == 0) return o >= -h && o <= h;
  double a = (-h - o) * inv, c = (h - o) * inv;
  if (a > c) std::swap(a, c);
  t0 = std::max(t0, a);
  t1 = std::min(t1, c);
  return t0 <= t1;
}

// The slab test in the box's own frame: the entry distance, or -1 for a miss.
inline double slabDistance(double lox, double loy, double ldx, double ldy, double invx, double invy, double hx, double hy,
                           double maxDistance) {
  double t0 = 0, t1 = maxDistance;
  if (!clipSlab(lox, ldx, invx, hx, t0, t1) || !clipSlab(loy, ldy, invy, hy, t0, t1)) return -1;
  return t0;
}

// Precomputed per ray: most boxes are upright (walls, the structure, agents),
// and for them the test needs no rotation and no division. Plain doubles, so
// an array of them costs nothing to declare.
struct Ray {
  double ox, oy, dx, dy, ix, iy;
};

inline Ray makeRay(Vec2 o, Vec2 d) { return {o.x, o.y, d.x, d.y, d.x != 0 ? 1 / d.x : 0, d.y != 0 ? 1 / d.y : 0}; }

// The ray against the box's footprint only; the caller knows the ray's height
// is within the box's z range.
// The ray against an upright cylinder's circle: entry distance, 0 inside, -1 for a miss.
inline double circleDistance(double px, double py, double dx, double dy, double radius, double maxDistance) {
  const double c = px * px + py * py - radius * radius;
  if (c <= 0) return 0;
  const double b = px * dx + py * dy;
  if (b >= 0) return -1;  // outside and heading away
  const double disc = b * b - c;
  if (disc < 0) return -1;
  const double t = -b - std::sqrt(disc);
  return t <= maxDistance ? t : -1;
}

inline double planarDistance(const Footprint& b, const Ray& r, double maxDistance) {
  const double px = r.ox - b.x, py = r.oy - b.y;
  if (b.round) return circleDistance(px, py, r.dx, r.dy, b.hx, maxDistance);
  if (b.sinYaw == 0 && b.cosYaw == 1) return slabDistance(px, py, r.dx, r.dy, r.ix, r.iy, b.hx, b.hy, maxDistance);
  const double lox = b.cosYaw * px + b.sinYaw * py, loy = -b.sinYaw * px + b.cosYaw * py;
  const double ldx = b.cosYaw * r.dx + b.sinYaw * r.dy, ldy = -b.sinYaw * r.dx + b.cosYaw * r.dy;
  return slabDistance(lox, loy, ldx, ldy, ldx != 0 ? 1 / ldx : 0, ldy != 0 ? 1 / ldy : 0, b.hx, b.hy, maxDistance);
}

inline double distanceTo(const Footprint& b, const Ray& r, double maxDistance, double height) {
  if (height < b.z0 || height > b.z1) return -1;
  return planarDistance(b, r, maxDistance);
}

}  // namespace ves::core::detail
