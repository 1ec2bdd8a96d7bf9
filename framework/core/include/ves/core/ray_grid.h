#pragma once
// A 2-D uniform grid over the arena. Each cell lists the entities whose bounds
// overlap it; a ray walks the cells it crosses (Amanatides-Woo) and tests only
// what is listed there, stopping at the first cell that cannot hold a nearer
// hit. Rays are horizontal at a given height and hit a box only if that height
// lies within the box's z range, so a block carried on top of an agent is
// above every floor-level ray.
#include <array>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <span>
#include <vector>

#include "ves/core/cell_lists.h"
#include "ves/core/entity.h"
#include "ves/core/vec2.h"

namespace ves::core {

struct RayHit {
  EntityId entity = kNoEntity;
  double distance = 0;  // from the ray origin
  Vec2 point;
  explicit operator bool() const { return entity != kNoEntity; }
};

// n horizontal rays at angles phase + k*2pi/n, k = 0..n-1 (a sonar ring).
// Directions and their inverses are worked out once, not at every cast.
class RayRing {
 public:
  RayRing(int count, double phase);
  // Turn the ring to a new phase (a ring fixed to a turning body), no allocation.
  void setPhase(double phase);
  int size() const { return static_cast<int>(directions_.size()); }
  double phase() const { return phase_; }
  std::span<const Vec2> directions() const { return directions_; }
  std::span<const Vec2> inverses() const { return inverses_; }  // 1/d per axis, 0 where d is 0

 private:
  double phase_;
  std::vector<Vec2> base_, directions_, inverses_;  // base_: at phase 0
};

class RayGrid {
 public:
  RayGrid(double minX, double minY, double maxX, double maxY, double cellSize);

  void insert(EntityId id, const Footprint& box);
  void update(EntityId id, const Footprint& box);  // cheap when the covered cells did not change
  // update() in two halves, for many moving entities at once: moved() may run
  // on many threads (each id once) and says whether the entity's cells
  // changed; then, in turn, changed() once and update() for those that did.
  bool moved(EntityId id, const Footprint& box);
  void changed() { ++generation_; }
  void remove(EntityId id);

  // First hit along origin + t*direction (direction of unit length), t in
  // [0, maxDistance]. Up to two entities (e.g. the caster itself) are ignored.
  RayHit cast(const EntityStore& store, Vec2 origin, Vec2 direction, double maxDistance, double height,
              EntityId ignoreA = kNoEntity, EntityId ignoreB = kNoEntity) const;

  // A ring of equally spaced rays from one origin: the same first hits as one
  // cast() per direction, found in one pass over the entities within reach,
  // each tested only against the rays that can reach it (or, for long rays in
  // a big world, by walking each ray's cells). `out` receives ring.size() hits.
  void castRing(const EntityStore& store, Vec2 origin, const RayRing& ring, double maxDistance, double height,
                EntityId ignore, RayHit* out) const;

  // A fan of `count` rays at angle + k*step (count*step less than half a turn),
  // e.g. a sweeping detector's rays for one frame: the same first hits as
  // count calls to cast(), in one pass that skips entities off the fan's wedge.
  void castFan(const EntityStore& store, Vec2 origin, double angle, double step, int count, double maxDistance,
               double height, EntityId ignore, RayHit* out) const;

  // Calls f(id) for every entity listed in the cells overlapping the box; an
  // entity spanning several cells may be reported more than once.
  template <class F>
  void forEachInBox(double minX, double minY, double maxX, double maxY, F&& f) const {
    int x0, y0, x1, y1;
    cellRange(minX, minY, maxX, maxY, x0, y0, x1, y1);
    for (int cy = y0; cy <= y1; ++cy)
      for (int cx = x0; cx <= x1; ++cx) {
        const auto c = static_cast<std::size_t>(cy * nx_ + cx);
        if (occupied(c)) cells_.each(c, f);
      }
  }

  // Checkpoints: each cell's list in its order (rays meeting two entities at
  // one distance take the first listed), and giving them back, with every
  // entity's cells found again from the store's boxes.
  std::vector<std::vector<EntityId>> cellLists() const;
  std::size_t cellCount() const { return cells_.size(); }
  void restoreCells(const EntityStore& store, std::vector<std::vector<EntityId>> cells);
  double cellSize() const { return cell_; }
  int columns() const { return nx_; }
  int rows() const { return ny_; }

 private:
  struct Span { int x0 = 0, y0 = 0, x1 = -1, y1 = -1; };
  // Every listed entity's position, gathered once per change of the grid (by
  // whichever cast first needs it, under a lock: casts run on many threads).
  struct Snapshot {
    std::atomic<std::uint64_t> generation{~0ull};
    std::vector<EntityId> ids;  // small boxes first, in insertion order, then large ones
    std::size_t firstLarge = 0;
    std::vector<int> position;  // index in ids by entity id, -1 if not listed
    std::vector<float> x, y, r2;
    std::vector<double> z0, z1;
    // Which entities a ray at a height can hit (1) or not (0), for the few
    // heights sensors use, worked out once per change; a slot of the current
    // generation is never rewritten, so readers need no lock.
    struct Seen {
      std::atomic<std::uint64_t> generation{~0ull};
      double height = 0;
      std::vector<float> flags;
    };
    std::array<Seen, 4> seen;
  };
  // Every entity within reach of one origin at one height, in snapshot order
  // (so ties between equally near boxes go the same way whatever the reach).
  struct AngularView {
    std::uint64_t owner = 0;  // the grid (its serial) and caster it was built for
    EntityId caster = kNoEntity;
    std::uint64_t generation = ~0ull;
    Vec2 origin;
    double height = 0;
    double reach = -1;  // built for rays up to this long (infinity: the whole grid)
    std::size_t count = 0, firstLarge = 0;
    const EntityId* ids = nullptr;  // the snapshot's, or `gathered`
    std::vector<EntityId> gathered;
    std::vector<float> x, y, r2;  // of the gathered entities (a whole-grid view reads the snapshot's)
    std::vector<int> picked;
    std::vector<float> seen;  // 1 where a ray at `height` can hit the entity
    std::vector<float> centre;  // direction of each entity's centre
    // Angular extent [from, from + width] and a distance no point of the
    // entity is nearer than; width < 0 codes an entity every ray starts inside
    // or one the rays do not see.
    std::vector<float> from, width, nearest;
  };
  // Kept until the grid changes, so a caster's ring and fans share one view:
  // per caster for whole-grid views, per thread otherwise. Casts for one
  // caster must come from one thread at a time; different casters may cast
  // at once.
  const AngularView& viewFrom(const EntityStore& store, Vec2 origin, double height, double maxDistance,
                              EntityId ignore) const;
  const Snapshot& snapshot(const EntityStore& store) const;
  const float* seenAt(const Snapshot& s, double height) const;  // nullptr: no slot free
  void cellRange(double minX, double minY, double maxX, double maxY, int& x0, int& y0, int& x1, int& y1) const;
  Span spanOf(const Footprint& box) const;
  bool reachesAll(double maxDistance) const;  // a ray this long from anywhere reaches every cell
  bool walkIsCheaper(double maxDistance, int rays) const;  // single casts beat a view
  void add(EntityId id, const Span& s);
  void erase(EntityId id, const Span& s);

  // Whether a cell lists anything: walks and views skip empty cells without
  // touching their lists (one cache miss each in a big world).
  bool occupied(std::size_t cell) const { return (occupied_[cell >> 6] >> (cell & 63)) & 1u; }
  void markCell(std::size_t cell) {
    const std::uint64_t bit = std::uint64_t{1} << (cell & 63);
    if (cells_.count(cell) == 0) occupied_[cell >> 6] &= ~bit; else occupied_[cell >> 6] |= bit;
  }
  // Each listed entity's bounding circle and height range in floats rounded
  // outward, so a walk rejects most entities without reading the store.
  struct Bound {
    float x = 0, y = 0, r = 0, z0 = 0, z1 = -1;
  };
  void bind(EntityId id, const Footprint& box);

  double minX_, minY_, cell_, inv_;
  int nx_, ny_;
  CellLists cells_;
  std::vector<std::uint64_t> occupied_;  // one bit per cell
  std::vector<Bound> bounds_;            // by entity id
  std::vector<Span> spans_;  // by entity id
  std::vector<EntityId> listed_;  // every entity in the grid, in insertion order
  std::uint64_t generation_ = 0;  // bumped by every change, invalidating views
  std::uint64_t serial_;  // unique to this grid in the process: a thread's scratch view names its grid by it
  mutable std::vector<AngularView> views_;  // by caster; sized as entities are inserted
  mutable Snapshot snapshot_;
  mutable std::mutex snapshotLock_;
};

// Exact ray / upright-box test shared by the grid and tests. Returns the entry
// distance, 0 when the origin is inside, or a negative value for a miss.
double rayBoxDistance(const Footprint& box, Vec2 origin, Vec2 direction, double maxDistance, double height);

}  // namespace ves::core
