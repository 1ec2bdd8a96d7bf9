// Rings and fans of rays from one origin (sonar rings, sweeping detectors).
// Instead of walking the grid once per ray, one pass over the entities finds,
// for each, the rays whose angle lies within its angular extent as seen from
// the origin, and tests only those exactly. The per-entity angles depend only
// on the origin, so they are computed once (in float, vectorisable, with a
// slack far above their error) and shared by every ring and fan cast from the
// same origin until something in the grid moves. Each cast then finds every
// entity's first and last ray in lanes too, so the exact tests are all that
// is left to do one entity at a time.
#include <algorithm>
#include <cmath>
#include <limits>

#include "ray_math.h"
#include "ves/core/ray_grid.h"

namespace ves::core {
using namespace detail;

namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr float kTwoPiF = 6.2831853f, kPiF = 3.1415927f;
constexpr double kSlack = 2e-3;  // rad; covers the float angles' error with room to spare
// Widths that are not widths: an entity every ray starts inside, one the rays
// do not see, and (only while a view is built) one whose extent is worked out
// from its corners.
constexpr float kEveryRay = -1, kNotSeen = -2, kByCorners = -3;
constexpr int kLanes = 256;  // entities whose ray ranges fit on the stack
constexpr double kLargeR2 = 8;  // ft^2: boxes with a half-diagonal over 2.8 ft are "large"

// The loops over entities run in AVX2 lanes (8 floats a step instead of 4)
// where the CPU has them; the build itself stays baseline x86-64.
// ThreadSanitizer's runtime is not up yet when ifunc resolvers run at load time
// (its build crashes in them), so a TSan build keeps one version.
#if defined(__x86_64__) && defined(__GNUC__) && defined(__GLIBC__) && !defined(__SANITIZE_THREAD__)  // clones need ifunc
#define VES_LANES __attribute__((target_clones("avx2", "default")))
#else
#define VES_LANES
#endif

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

// Truncation is floor and ceiling only for values of one sign; these are for both.
inline int floorLanes(float x) {
  const int t = static_cast<int>(x);
  return t - static_cast<int>(x < static_cast<float>(t));
}
inline int ceilLanes(float x) {
  const int t = static_cast<int>(x);
  return t + static_cast<int>(static_cast<float>(t) < x);
}

// The entity is one the view saw at the rays' height, so no height test here.
inline void testRay(const Footprint& box, EntityId id, const Ray& ray, double maxDistance, double nearest,
                    RayHit& out) {
  if (nearest >= out.distance) return;  // a nearer hit hides all of it
  const double t = planarDistance(box, ray, std::min(maxDistance, out.distance));
  if (t >= 0 && t < out.distance) {
    out.distance = t;
    out.entity = id;
  }
}

// The exact angular extent of a large or near box, relative to its centre's
// direction; false when the origin is inside it (every ray starts in it).
// Seen from outside, a convex box spans less than half a turn, so its corners
// are ordered by cross products and only the two extreme ones need an angle.
bool cornerSpan(const Footprint& b, Vec2 o, double& lo, double& hi) {
  if (b.contains(o.x, o.y)) return false;
  if (b.round) {  // a circle: exactly asin(r / d) either side of its centre
    const double d = std::hypot(b.x - o.x, b.y - o.y);
    hi = std::asin(std::min(1.0, b.hx / d));
    lo = -hi;
    return true;
  }
  const Vec2 v{b.x - o.x, b.y - o.y};
  Vec2 cw, ccw;
  for (int c = 0; c < 4; ++c) {
    const double sx = (c & 1) ? b.hx : -b.hx, sy = (c & 2) ? b.hy : -b.hy;
    const Vec2 w{b.x + b.cosYaw * sx - b.sinYaw * sy - o.x, b.y + b.sinYaw * sx + b.cosYaw * sy - o.y};
    if (c == 0) cw = ccw = w;
    if (ccw.cross(w) > 0) ccw = w;
    if (w.cross(cw) > 0) cw = w;
  }
  lo = std::min(0.0, fastAtan2(v.cross(cw), v.dot(cw)));
  hi = std::max(0.0, fastAtan2(v.cross(ccw), v.dot(ccw)));
  return true;
}

// The per-entity angles of a view, in lanes: no branches, so it vectorises.
// Small and far entities get their extent from the bounding circle's angular
// half-width (asin(x) <= 1.05 x for x <= 0.5); large or near ones are marked
// for their corners; unseen ones are marked so.
VES_LANES void angles(const float* __restrict x, const float* __restrict y, const float* __restrict r2,
            const float* __restrict seen, std::size_t n, float ox, float oy, float* __restrict from,
            float* __restrict width, float* __restrict nearest, float* __restrict centre) {
  for (std::size_t i = 0; i < n; ++i) {
    const float dx = x[i] - ox, dy = y[i] - oy;
    const float d2 = dx * dx + dy * dy;
    const float c = atan2Lanes(dy, dx);
    const float ratio = r2[i] / std::max(d2, 1e-30f);
    const float w = 1.05f * std::sqrt(ratio) + static_cast<float>(kSlack);
    // Selections as arithmetic (GCC keeps conditional expressions on flags
    // out of vector lanes); each code comes out exact.
    const float small = static_cast<float>(ratio < 0.25f), visible = seen[i];
    centre[i] = c;
    from[i] = small * visible * (c - w);
    width[i] = visible * (small * (2 * w - kByCorners) + kByCorners - kNotSeen) + kNotSeen;
    nearest[i] = std::sqrt(d2) - std::sqrt(r2[i]) - 1e-3f;  // no point of the box is nearer
  }
}

// Every entity's first and last ray of a ring, k0..k1 before wrapping; k1 < k0
// when it has none (unseen, out of reach, or between two rays). The extent's
// start goes into [0, 2pi) from the first ray; it then spans less than a turn,
// so indices need at most one wrap.
VES_LANES void ringRanges(const float* __restrict from, const float* __restrict width, const float* __restrict nearest,
                std::size_t n, float base, float invStep, float reach, int rays, int* __restrict k0,
                int* __restrict k1) {
  for (std::size_t i = 0; i < n; ++i) {
    float f = from[i] - base;  // within (-3pi, 2pi)
    f += f < 0 ? kTwoPiF : 0.0f;
    f += f < 0 ? kTwoPiF : 0.0f;
    const float w = width[i];
    const int a = ceilLanes(f * invStep), b = floorLanes((f + std::max(w, 0.0f)) * invStep);
    // Flags as all-ones masks, for the same reason.
    const int every = -static_cast<int>(w == kEveryRay);
    const int none = -(static_cast<int>(w == kNotSeen) | static_cast<int>(nearest[i] > reach));
    k0[i] = a & ~(every | none);
    k1[i] = (b & ~every) | ((rays - 1) & every) | none;
  }
}

// The same for a fan of `rays` rays from angle `start`, `step` apart.
VES_LANES void fanRanges(const float* __restrict from, const float* __restrict width, const float* __restrict nearest,
               std::size_t n, float start, float invStep, float span, float reach, int rays, int* __restrict k0,
               int* __restrict k1) {
  constexpr float kBound = 1e7f;  // keeps the int conversion defined for tiny steps
  for (std::size_t i = 0; i < n; ++i) {
    // The extent's start into [-pi, pi) from the first ray: extent and fan
    // each span less than half a turn, so that is the only place they can meet.
    float f = from[i] - start;  // within (-3pi, 2pi)
    f += f < -kPiF ? kTwoPiF : 0.0f;
    f += f < -kPiF ? kTwoPiF : 0.0f;
    f -= f >= kPiF ? kTwoPiF : 0.0f;
    const float w = width[i], to = f + std::max(w, 0.0f);
    const int a = ceilLanes(std::min(std::max(f * invStep, -kBound), kBound));
    const int b = floorLanes(std::min(std::max(to * invStep, -kBound), kBound));
    const int everyFlag = static_cast<int>(w == kEveryRay), every = -everyFlag;
    const int off = (static_cast<int>(to < 0) | static_cast<int>(f > span)) & (1 - everyFlag);
    const int none = -(static_cast<int>(w == kNotSeen) | static_cast<int>(nearest[i] > reach) | off);
    k0[i] = std::max(0, a) & ~(every | none);
    k1[i] = (std::min(rays - 1, b) & ~every) | ((rays - 1) & every) | none;
  }
}

// Scratch for one cast's ray ranges: on the stack for the usual entity counts.
struct RangeBuffer {
  explicit RangeBuffer(std::size_t n) {
    if (n > kLanes) {
      many.resize(2 * n);
      k0 = many.data();
      k1 = many.data() + n;
    }
  }
  int first[kLanes], last[kLanes];
  std::vector<int> many;
  int* k0 = first;
  int* k1 = last;
};

void clear(RayHit* out, int n) {
  for (int k = 0; k < n; ++k) out[k] = RayHit{EntityId{kNoEntity}, std::numeric_limits<double>::infinity(), {}};
}

void finish(RayHit* out, int n, Vec2 o, const Ray* rays) {
  for (int k = 0; k < n; ++k) {
    if (out[k].entity == kNoEntity) out[k].distance = 0;
    else out[k].point = o + Vec2{rays[k].dx, rays[k].dy} * out[k].distance;
  }
}

}  // namespace

RayRing::RayRing(int count, double phase) : phase_(phase) {
  for (int k = 0; k < count; ++k) {
    base_.push_back(fromAngle(kTwoPi * k / count));
    const Vec2 d = fromAngle(phase + kTwoPi * k / count);
    directions_.push_back(d);
    const Ray r = makeRay({}, d);
    inverses_.push_back({r.ix, r.iy});
  }
}

void RayRing::setPhase(double phase) {
  phase_ = phase;
  const Vec2 turn = fromAngle(phase);
  for (std::size_t k = 0; k < base_.size(); ++k) {
    const Vec2 b = base_[k];
    const Vec2 d{b.x * turn.x - b.y * turn.y, b.x * turn.y + b.y * turn.x};
    directions_[k] = d;
    const Ray r = makeRay({}, d);
    inverses_[k] = {r.ix, r.iy};
  }
}

const RayGrid::Snapshot& RayGrid::snapshot(const EntityStore& store) const {
  Snapshot& s = snapshot_;
  if (s.generation.load(std::memory_order_acquire) == generation_) return s;
  std::lock_guard lock(snapshotLock_);
  if (s.generation.load(std::memory_order_relaxed) == generation_) return s;  // another cast built it
  // Large boxes (walls) go last: by the time a ray reaches them it often has
  // a nearer hit already, and their exact distance (see viewFrom) then
  // spares the test.
  s.ids.clear();
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) s.firstLarge = s.ids.size();
    for (EntityId id : listed_) {
      const Footprint& b = store[id].box;
      if ((b.hx * b.hx + b.hy * b.hy > kLargeR2) == (pass == 1)) s.ids.push_back(id);
    }
  }
  const std::size_t n = s.ids.size();
  s.position.assign(spans_.size(), -1);
  s.x.resize(n);
  s.y.resize(n);
  s.r2.resize(n);
  s.z0.resize(n);
  s.z1.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Footprint& b = store[s.ids[i]].box;
    s.position[s.ids[i]] = static_cast<int>(i);
    s.x[i] = static_cast<float>(b.x);
    s.y[i] = static_cast<float>(b.y);
    s.r2[i] = static_cast<float>(b.hx * b.hx + b.hy * b.hy);
    s.z0[i] = b.z0;
    s.z1[i] = b.z1;
  }
  s.generation.store(generation_, std::memory_order_release);
  return s;
}

const float* RayGrid::seenAt(const Snapshot& s, double height) const {
  for (const Snapshot::Seen& slot : s.seen)
    if (slot.generation.load(std::memory_order_acquire) == generation_ && slot.height == height) return slot.flags.data();
  std::lock_guard lock(snapshotLock_);
  for (Snapshot::Seen& slot : snapshot_.seen) {
    const std::uint64_t g = slot.generation.load(std::memory_order_relaxed);
    if (g == generation_ && slot.height == height) return slot.flags.data();  // another cast made it
    if (g == generation_) continue;
    slot.height = height;
    slot.flags.resize(s.ids.size());
    for (std::size_t i = 0; i < s.ids.size(); ++i) slot.flags[i] = height >= s.z0[i] && height <= s.z1[i] ? 1.0f : 0.0f;
    slot.generation.store(generation_, std::memory_order_release);
    return slot.flags.data();
  }
  return nullptr;
}

const RayGrid::AngularView& RayGrid::viewFrom(const EntityStore& store, Vec2 o, double height, double maxDistance,
                                              EntityId ignore) const {
  const bool everything = reachesAll(maxDistance);
  const double reach = everything ? std::numeric_limits<double>::infinity() : maxDistance;
  // Only the cells within reach, unless they are most of the grid: then
  // every entity, as flat arrays, is cheaper than the cells' lists.
  int x0 = 0, y0 = 0, x1 = nx_ - 1, y1 = ny_ - 1;
  if (!everything) cellRange(o.x - reach, o.y - reach, o.x + reach, o.y + reach, x0, y0, x1, y1);
  const bool whole = everything || 4.0 * (x1 - x0 + 1) * (y1 - y0 + 1) >= 1.0 * nx_ * ny_;
  // A whole-grid view is worth keeping per caster (its ring and fans share
  // it). A view of a few cells is cheaper to rebuild than to fetch from a
  // cache of thousands: it lives in this thread's scratch, which the same
  // caster's next cast (its sensors run one after another on one thread)
  // still finds.
  thread_local AngularView scratch;
  AngularView* v = &scratch;
  if (whole && ignore != kNoEntity && ignore < views_.size()) v = &views_[ignore];
  if (v->owner == serial_ && v->caster == ignore && v->generation == generation_ && v->origin.x == o.x &&
      v->origin.y == o.y && v->height == height && v->reach >= reach)
    return *v;
  const Snapshot& s = snapshot(store);
  v->owner = serial_;
  v->caster = ignore;
  v->generation = generation_;
  v->origin = o;
  v->height = height;
  v->reach = reach;
  const int self = ignore < s.position.size() ? s.position[ignore] : -1;
  const float *x, *y, *r2, *seen;
  if (whole) {
    v->reach = std::numeric_limits<double>::infinity();  // it holds everything: good for any ray
    v->count = s.ids.size();
    v->firstLarge = s.firstLarge;
    v->ids = s.ids.data();
    x = s.x.data(), y = s.y.data(), r2 = s.r2.data();
    seen = seenAt(s, height);
    if (!seen) {  // a fifth height in one frame: this view's own flags
      v->seen.resize(v->count);
      for (std::size_t i = 0; i < v->count; ++i) v->seen[i] = height >= s.z0[i] && height <= s.z1[i] ? 1.0f : 0.0f;
      seen = v->seen.data();
    }
  } else {
    std::vector<int>& picked = v->picked;
    picked.clear();
    for (int cy = y0; cy <= y1; ++cy)
      for (int cx = x0; cx <= x1; ++cx) {
        const auto cell = static_cast<std::size_t>(cy * nx_ + cx);
        if (!occupied(cell)) continue;
        cells_.each(cell, [&](EntityId id) {
          const int i = s.position[id];
          if (i != self && height >= s.z0[static_cast<std::size_t>(i)] && height <= s.z1[static_cast<std::size_t>(i)])
            picked.push_back(i);
        });
      }
    std::sort(picked.begin(), picked.end());  // snapshot order, each once
    picked.erase(std::unique(picked.begin(), picked.end()), picked.end());
    const std::size_t n = picked.size();
    v->count = n;
    v->firstLarge = static_cast<std::size_t>(std::lower_bound(picked.begin(), picked.end(), static_cast<int>(s.firstLarge)) -
                                             picked.begin());
    for (auto* a : {&v->x, &v->y, &v->r2}) a->resize(n);
    v->gathered.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const auto i = static_cast<std::size_t>(picked[k]);
      v->gathered[k] = s.ids[i];
      v->x[k] = s.x[i];
      v->y[k] = s.y[i];
      v->r2[k] = s.r2[i];
    }
    v->ids = v->gathered.data();
    v->seen.assign(n, 1.0f);
    seen = v->seen.data();
    x = v->x.data(), y = v->y.data(), r2 = v->r2.data();
  }
  const std::size_t n = v->count;
  for (auto* a : {&v->from, &v->width, &v->nearest, &v->centre}) a->resize(n);
  angles(x, y, r2, seen, n, static_cast<float>(o.x), static_cast<float>(o.y), v->from.data(), v->width.data(),
         v->nearest.data(), v->centre.data());
  if (whole && self >= 0) v->width[static_cast<std::size_t>(self)] = kNotSeen;  // the caster
  // Large or near ones (walls) by their exact corners, once here for every cast of this view.
  for (std::size_t i = 0; i < n; ++i) {
    if (v->width[i] != kByCorners) continue;
    double lo, hi;
    if (cornerSpan(store[v->ids[i]].box, o, lo, hi)) {
      v->from[i] = static_cast<float>(v->centre[i] + lo - kSlack);
      v->width[i] = static_cast<float>(hi - lo + 2 * kSlack);
    } else {
      v->from[i] = 0;
      v->width[i] = kEveryRay;  // the origin is inside it
    }
  }
  // For large boxes the bounding circle says little (a wall's is half the
  // arena): their exact distance, less the same margin as the others'.
  for (std::size_t i = v->firstLarge; i < n; ++i) {
    if (v->width[i] == kNotSeen) continue;
    const Footprint& b = store[v->ids[i]].box;
    const double px = o.x - b.x, py = o.y - b.y;
    if (b.round) {
      v->nearest[i] = static_cast<float>(std::max(std::hypot(px, py) - b.hx, 0.0)) - 1e-3f;
      continue;
    }
    const double lx = b.cosYaw * px + b.sinYaw * py, ly = -b.sinYaw * px + b.cosYaw * py;
    const double ex = std::max(std::fabs(lx) - b.hx, 0.0), ey = std::max(std::fabs(ly) - b.hy, 0.0);
    v->nearest[i] = static_cast<float>(std::sqrt(ex * ex + ey * ey)) - 1e-3f;
  }
  return *v;
}

// Long rays in a big world: a view would list every entity in a wide square
// around the origin, while walking the few rays' cells costs their length.
bool RayGrid::walkIsCheaper(double maxDistance, int rays) const {
  if (reachesAll(maxDistance)) return false;
  const double side = 2 * maxDistance * inv_ + 2;
  const double box = std::min<double>(side, nx_) * std::min<double>(side, ny_);
  return box > 4.0 * rays * (maxDistance * inv_ + 1);
}

void RayGrid::castRing(const EntityStore& store, Vec2 o, const RayRing& ring, double maxDistance, double height,
                       EntityId ignore, RayHit* out) const {
  const int n = ring.size();
  if (walkIsCheaper(maxDistance, n)) {
    for (int k = 0; k < n; ++k) out[k] = cast(store, o, ring.directions()[static_cast<std::size_t>(k)], maxDistance, height, ignore);
    return;
  }
  clear(out, n);
  Ray local[64];
  std::vector<Ray> many(n > 64 ? static_cast<std::size_t>(n) : 0);
  Ray* rays = n > 64 ? many.data() : local;
  const auto dirs = ring.directions(), inverses = ring.inverses();
  for (std::size_t k = 0; k < dirs.size(); ++k)
    rays[k] = Ray{o.x, o.y, dirs[k].x, dirs[k].y, inverses[k].x, inverses[k].y};
  const AngularView& v = viewFrom(store, o, height, maxDistance, ignore);
  const float reach = reachesAll(maxDistance) ? std::numeric_limits<float>::infinity() : static_cast<float>(maxDistance);
  const double base = turnOf(ring.phase());
  RangeBuffer r(v.count);
  ringRanges(v.from.data(), v.width.data(), v.nearest.data(), v.count, static_cast<float>(base),
             static_cast<float>(n / kTwoPi), reach, n, r.k0, r.k1);
  for (std::size_t i = 0; i < v.count; ++i) {
    const int k0 = r.k0[i], k1 = std::min(r.k1[i], r.k0[i] + n - 1);
    if (k1 < k0) continue;  // most entities fall between two rays
    const EntityId id = v.ids[i];
    const Footprint& box = store[id].box;
    const double nearest = v.nearest[i];
    for (int k = k0; k <= k1; ++k) {
      const int j = k >= n ? (k >= 2 * n ? k - 2 * n : k - n) : k;
      testRay(box, id, rays[j], maxDistance, nearest, out[j]);
    }
  }
  finish(out, n, o, rays);
}

void RayGrid::castFan(const EntityStore& store, Vec2 o, double angle, double step, int count, double maxDistance,
                      double height, EntityId ignore, RayHit* out) const {
  if (walkIsCheaper(maxDistance, count)) {
    const Vec2 turn = fromAngle(step);
    Vec2 d = fromAngle(angle);
    for (int k = 0; k < count; ++k) {
      out[k] = cast(store, o, d, maxDistance, height, ignore);
      d = Vec2{d.x * turn.x - d.y * turn.y, d.x * turn.y + d.y * turn.x};
    }
    return;
  }
  clear(out, count);
  Ray local[64];
  std::vector<Ray> many(count > 64 ? static_cast<std::size_t>(count) : 0);
  Ray* rays = count > 64 ? many.data() : local;
  // Directions by rotation from the first: one sincos for the fan, not one a ray.
  const Vec2 turn = fromAngle(step);
  Vec2 d = fromAngle(angle);
  for (int k = 0; k < count; ++k) {
    rays[k] = makeRay(o, d);
    d = Vec2{d.x * turn.x - d.y * turn.y, d.x * turn.y + d.y * turn.x};
  }
  const AngularView& v = viewFrom(store, o, height, maxDistance, ignore);
  const float reach = reachesAll(maxDistance) ? std::numeric_limits<float>::infinity() : static_cast<float>(maxDistance);
  const double start = turnOf(angle);
  RangeBuffer r(v.count);
  fanRanges(v.from.data(), v.width.data(), v.nearest.data(), v.count, static_cast<float>(start),
            static_cast<float>(1 / step), static_cast<float>(step * (count - 1)), reach, count, r.k0, r.k1);
  for (std::size_t i = 0; i < v.count; ++i) {
    const int k0 = r.k0[i], k1 = r.k1[i];
    if (k1 < k0) continue;
    const EntityId id = v.ids[i];
    const Footprint& box = store[id].box;
    const double nearest = v.nearest[i];
    for (int k = k0; k <= k1; ++k) testRay(box, id, rays[k], maxDistance, nearest, out[k]);
  }
  finish(out, count, o, rays);
}

}  // namespace ves::core
