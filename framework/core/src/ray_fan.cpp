// Rings and fans of rays from one origin (sonar rings, sweeping detectors).
// Instead of walking the grid once per ray, one pass over the entities finds,
// for each, the rays whose angle lies within its angular extent as seen from
// the origin, and tests only those exactly. The per-entity angles depend only
// on the origin, so they are computed once (in float, vectorisable, with a
// slack far above their error) and shared by every ring and fan cast from the
// same origin until something in the grid moves.
#include <cmath>
#include <limits>

#include "ray_math.h"
#include "ves/core/ray_grid.h"

namespace ves::core {
using namespace detail;

namespace {

constexpr double kTwoPi = 6.283185307179586, kPi = 3.141592653589793;
constexpr double kSlack = 2e-3;  // rad; covers the float angle's error with room to spare
// Widths that are not widths: an entity every ray starts inside, or one the rays do not see.
constexpr double kEveryRay = -1, kNotSeen = -2;

// atan2 without branches, so the loop over entities vectorises.
inline float atan2Lanes(float y, float x) {
  const float ax = std::fabs(x), ay = std::fabs(y);
  const float mx = std::max(ax, ay), mn = std::min(ax, ay);
  const float a = mn / std::max(mx, 1e-30f);
  const float s = a * a;
  float r = ((((((-0.0040540580f * s + 0.0218612288f) * s - 0.0559098861f) * s + 0.0964200441f) * s - 0.1390853351f) * s +
              0.1994653599f) * s - 0.3332985605f) * s * a + a;
  // Selections as arithmetic: the compiler then keeps the loop in vector lanes.
  const float swapped = static_cast<float>(ay > ax), west = static_cast<float>(x < 0);
  r += swapped * (1.57079632679f - 2 * r);
  r += west * (3.14159265359f - 2 * r);
  return std::copysign(r, y);
}

inline void testRay(const EntityStore& store, EntityId id, const Ray& ray, double maxDistance, double height, RayHit& out,
                    double nearest = -1) {
  if (nearest >= out.distance) return;  // a nearer hit hides all of it
  const double t = distanceTo(store[id].box, ray, std::min(maxDistance, out.distance), height);
  if (t >= 0 && t < out.distance) {
    out.distance = t;
    out.entity = id;
  }
}

// The exact angular extent of a large or near box, relative to its centre's
// direction; false when the origin is inside it (every ray starts in it).
bool cornerSpan(const Footprint& b, Vec2 o, double& lo, double& hi) {
  if (b.contains(o.x, o.y)) return false;
  const Vec2 v{b.x - o.x, b.y - o.y};
  lo = hi = 0;
  for (int c = 0; c < 4; ++c) {
    const double sx = (c & 1) ? b.hx : -b.hx, sy = (c & 2) ? b.hy : -b.hy;
    const Vec2 w{b.x + b.cosYaw * sx - b.sinYaw * sy - o.x, b.y + b.sinYaw * sx + b.cosYaw * sy - o.y};
    const double a = fastAtan2(v.cross(w), v.dot(w));  // a convex box seen from outside spans less than half a turn
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  }
  return true;
}

// The per-entity angles of a view, in lanes: no branches, so it vectorises.
void angles(const float* __restrict dx, const float* __restrict dy, const float* __restrict r2, std::size_t n,
            float* __restrict centre, float* __restrict half, float* __restrict nearest) {
  for (std::size_t i = 0; i < n; ++i) {
    const float d2 = dx[i] * dx[i] + dy[i] * dy[i];
    centre[i] = atan2Lanes(dy[i], dx[i]);
    // Small and far: the rays within the bounding circle's angular half-width
    // (asin(x) <= 1.05 x for x <= 0.5). Large or near: -1, exact corners later.
    const float ratio = r2[i] / std::max(d2, 1e-30f);
    const float w = 1.05f * std::sqrt(ratio) + static_cast<float>(kSlack);
    const float small = static_cast<float>(ratio < 0.25f);
    half[i] = small * (w + 1.0f) - 1.0f;
    nearest[i] = std::sqrt(d2) - std::sqrt(r2[i]) - 1e-3f;  // no point of the box is nearer
  }
}

// The rays of a ring within each extent: indices k0..k1 (before wrapping).
// The extent's start goes into [0, 2pi) from the first ray; it then spans less
// than a turn, so indices need at most one wrap. Extents start within
// (-2pi, 2pi), so two conditional turns do; all values are then >= 0 and
// truncation is floor.
void rayRanges(const double* __restrict from, const double* __restrict width, std::size_t n, double base,
               double invStep, int* __restrict k0, int* __restrict k1) {
  for (std::size_t i = 0; i < n; ++i) {
    double f = from[i] - base;
    f += f < 0 ? kTwoPi : 0;
    f += f < 0 ? kTwoPi : 0;
    const double a = f * invStep, b = (f + std::max(width[i], 0.0)) * invStep;
    const int ta = static_cast<int>(a);
    k0[i] = ta + (static_cast<double>(ta) < a ? 1 : 0);
    k1[i] = static_cast<int>(b);
  }
}

}  // namespace

const RayGrid::Snapshot& RayGrid::snapshot(const EntityStore& store) const {
  if (snapshot_.generation == generation_) return snapshot_;
  Snapshot& s = snapshot_;
  s.generation = generation_;
  const std::size_t n = listed_.size();
  s.ids.assign(listed_.begin(), listed_.end());
  s.x.resize(n);
  s.y.resize(n);
  s.r2.resize(n);
  s.z0.resize(n);
  s.z1.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Footprint& b = store[listed_[i]].box;
    s.x[i] = static_cast<float>(b.x);
    s.y[i] = static_cast<float>(b.y);
    s.r2[i] = static_cast<float>(b.hx * b.hx + b.hy * b.hy);
    s.z0[i] = b.z0;
    s.z1[i] = b.z1;
  }
  return s;
}

const RayGrid::AngularView& RayGrid::viewFrom(const EntityStore& store, Vec2 o, double height, EntityId ignore) const {
  AngularView* v = &scratch_;
  if (ignore != kNoEntity) {
    if (views_.size() <= ignore) views_.resize(ignore + 1);
    v = &views_[ignore];
    if (v->generation == generation_ && v->origin.x == o.x && v->origin.y == o.y && v->height == height) return *v;
  }
  // Positions are gathered once a frame for every caster; each caster's view
  // is then a few passes over flat arrays.
  const Snapshot& s = snapshot(store);
  v->generation = generation_;
  v->origin = o;
  v->height = height;
  const std::size_t n = s.ids.size();
  v->count = n;
  v->ids = s.ids.data();
  for (auto* a : {&v->dx, &v->dy, &v->centre, &v->halfWidth, &v->nearest}) a->resize(n);
  v->from.resize(n);
  v->width.resize(n);
  const float ox = static_cast<float>(o.x), oy = static_cast<float>(o.y);
  for (std::size_t i = 0; i < n; ++i) {
    v->dx[i] = s.x[i] - ox;
    v->dy[i] = s.y[i] - oy;
  }
  angles(v->dx.data(), v->dy.data(), s.r2.data(), n, v->centre.data(), v->halfWidth.data(), v->nearest.data());
  // Each entity's angular extent [from, from + width]; large or near ones
  // (walls) by their exact corners, once here for every cast of this view.
  for (std::size_t i = 0; i < n; ++i) {
    if (s.ids[i] == ignore || height < s.z0[i] || height > s.z1[i]) {
      v->width[i] = kNotSeen;
      continue;
    }
    const double c = v->centre[i], w = v->halfWidth[i];
    if (w >= 0) {
      v->from[i] = c - w;
      v->width[i] = 2 * w;
      continue;
    }
    double lo, hi;
    if (cornerSpan(store[s.ids[i]].box, o, lo, hi)) {
      v->from[i] = c + lo - kSlack;
      v->width[i] = hi - lo + 2 * kSlack;
    } else {
      v->from[i] = 0;
      v->width[i] = kEveryRay;  // the origin is inside it
    }
  }
  return *v;
}

void RayGrid::castRing(const EntityStore& store, Vec2 o, std::span<const Vec2> dirs, double phase, double maxDistance,
                       double height, EntityId ignore, RayHit* out) const {
  const int n = static_cast<int>(dirs.size());
  for (int k = 0; k < n; ++k) out[k] = RayHit{EntityId{kNoEntity}, std::numeric_limits<double>::infinity(), {}};
  Ray local[64];
  std::vector<Ray> many(n > 64 ? static_cast<std::size_t>(n) : 0);
  Ray* rays = n > 64 ? many.data() : local;
  for (int k = 0; k < n; ++k) rays[k] = makeRay(o, dirs[static_cast<std::size_t>(k)]);
  const AngularView& v = viewFrom(store, o, height, ignore);
  const bool all = reachesAll(maxDistance);
  const double invStep = n / kTwoPi;
  const double base = phase - kTwoPi * floorInt(phase * (1 / kTwoPi));  // phase in [0, 2pi)
  // Every entity's first and last ray, in lanes; most entities fall between
  // two rays, and the loop below then passes them at the cost of a compare.
  int first[256], last[256];
  std::vector<int> firstMany, lastMany;
  int* k0s = first;
  int* k1s = last;
  if (v.count > 256) {
    firstMany.resize(v.count);
    lastMany.resize(v.count);
    k0s = firstMany.data();
    k1s = lastMany.data();
  }
  rayRanges(v.from.data(), v.width.data(), v.count, base, invStep, k0s, k1s);
  for (std::size_t i = 0; i < v.count; ++i) {
    const int k0 = k0s[i], k1 = k1s[i];
    if (k1 < k0 && v.width[i] >= 0) continue;
    const EntityId id = v.ids[i];
    if (!all && v.nearest[i] > maxDistance) continue;
    if (v.width[i] < 0) {
      if (v.width[i] == kEveryRay)
        for (int k = 0; k < n; ++k) testRay(store, id, rays[k], maxDistance, height, out[k]);
      continue;
    }
    for (int k = k0; k <= k1 && k - k0 < n; ++k) {
      const int j = k >= n ? (k >= 2 * n ? k - 2 * n : k - n) : k;
      testRay(store, id, rays[j], maxDistance, height, out[j], v.nearest[i]);
    }
  }
  for (int k = 0; k < n; ++k) {
    if (out[k].entity == kNoEntity) out[k].distance = 0;
    else out[k].point = o + dirs[static_cast<std::size_t>(k)] * out[k].distance;
  }
}

void RayGrid::castFan(const EntityStore& store, Vec2 o, double angle, double step, int count, double maxDistance,
                      double height, EntityId ignore, RayHit* out) const {
  Ray local[64];
  std::vector<Ray> many(count > 64 ? static_cast<std::size_t>(count) : 0);
  Ray* rays = count > 64 ? many.data() : local;
  // Directions by rotation from the first: one sincos for the fan, not one a ray.
  const Vec2 turn = fromAngle(step);
  Vec2 d = fromAngle(angle);
  for (int k = 0; k < count; ++k) {
    out[k] = RayHit{EntityId{kNoEntity}, std::numeric_limits<double>::infinity(), {}};
    rays[k] = makeRay(o, d);
    d = Vec2{d.x * turn.x - d.y * turn.y, d.x * turn.y + d.y * turn.x};
  }
  const AngularView& v = viewFrom(store, o, height, ignore);
  const bool all = reachesAll(maxDistance);
  const double invStep = 1 / step, span = step * (count - 1);
  const double start = angle - kTwoPi * floorInt(angle * (1 / kTwoPi));  // in [0, 2pi)
  for (std::size_t i = 0; i < v.count; ++i) {
    const EntityId id = v.ids[i];
    if (!all && v.nearest[i] > maxDistance) continue;
    if (v.width[i] < 0) {
      if (v.width[i] == kEveryRay)
        for (int k = 0; k < count; ++k) testRay(store, id, rays[k], maxDistance, height, out[k]);
      continue;
    }
    // The extent's start into [-pi, pi) from the first ray: extent and fan
    // each span less than half a turn, so that is the only place they can meet.
    double from = v.from[i] - start;  // within (-3pi, 2pi)
    from += from < -kPi ? kTwoPi : 0;
    from += from < -kPi ? kTwoPi : 0;
    from -= from >= kPi ? kTwoPi : 0;
    const double to = from + v.width[i];
    if (to < 0 || from > span) continue;
    const int k0 = std::max(0, ceilInt(from * invStep)), k1 = std::min(count - 1, floorInt(to * invStep));
    for (int k = k0; k <= k1; ++k) testRay(store, id, rays[k], maxDistance, height, out[k], v.nearest[i]);
  }
  for (int k = 0; k < count; ++k) {
    if (out[k].entity == kNoEntity) out[k].distance = 0;
    else out[k].point = o + Vec2{rays[k].dx, rays[k].dy} * out[k].distance;
  }
}

}  // namespace ves::core
