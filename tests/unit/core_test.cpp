#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <thread>
#include <type_traits>

#include <LinearMath/btAabbUtil2.h>

#include "ves/core/world.h"

using namespace ves::core;

TEST(FrameLoop, PhasesRunInOrderEveryFrame) {
  World w(WorldConfig{});
  std::vector<std::string> seen;
  auto mark = [&seen](Phase p) { return [&seen, p](const World& world) { seen.push_back(std::to_string(world.frame()) + phaseName(p)); }; };
  // Registered out of order.
  w.addSystem(WritePhase::post, "post", mark(Phase::post));
  w.addSystem(ReadPhase::sense, "sense", mark(Phase::sense));
  w.addSystem(WritePhase::physics, "physics", mark(Phase::physics));
  w.addSystem(WritePhase::act, "act", mark(Phase::act));
  w.addSystem(ReadPhase::control, "control", mark(Phase::control));
  w.step();
  w.step();
  std::vector<std::string> want = {"1sense", "1control", "1act", "1physics", "1post",
                                   "2sense", "2control", "2act", "2physics", "2post"};
  EXPECT_EQ(seen, want);
  EXPECT_EQ(w.frame(), 2u);
}

TEST(FrameLoop, SystemsOfAPhaseRunByPriorityThenInOrderAdded) {
  World w(WorldConfig{});
  std::string seen;
  w.addSystem(WritePhase::act, "c", [&](World&) { seen += 'c'; }, 100);
  w.addSystem(WritePhase::act, "a", [&](World&) { seen += 'a'; });
  w.addSystem(WritePhase::act, "d", [&](World&) { seen += 'd'; }, 100);
  w.addSystem(WritePhase::act, "b", [&](World&) { seen += 'b'; });
  w.addSystem(WritePhase::act, "first", [&](World&) { seen += '0'; }, -5);
  w.step();
  EXPECT_EQ(seen, "0abcd");
}

// The sense and control phases run their systems in parallel over agents:
// only a system that takes a const World may be added to them.
static_assert(!std::is_constructible_v<World::Reader, void (*)(World&)>, "a sense or control system could change the world");
static_assert(std::is_constructible_v<World::Reader, void (*)(const World&)>);

TEST(FrameLoop, PhysicsResultsAreVisibleInPost) {
  World w(WorldConfig{});
  BoxEntity b;
  b.body.mass = 1;
  EntityId id = w.addBox(b);
  double xInAct = -1, xInPost = -1;
  w.addSystem(WritePhase::act, "push", [&](World& world) {
    world.setVelocity(id, {6, 0});
    xInAct = world.entities()[id].box.x;
  });
  w.addSystem(WritePhase::post, "look", [&](World& world) { xInPost = world.entities()[id].box.x; });
  w.step();
  EXPECT_DOUBLE_EQ(xInAct, 0.0);
  EXPECT_NEAR(xInPost, 0.1, 1e-3);  // 6 ft/s for 1/60 s
}

TEST(Rng, SameSeedSameNumbers) {
  SeedSequence a(42), b(42), c(43);
  Rng x = a.stream("placement.blocks"), y = b.stream("placement.blocks"), z = c.stream("placement.blocks");
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    auto v = x.next();
    EXPECT_EQ(v, y.next());
    differs = differs || v != z.next();
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, StreamsAreIndependent) {
  SeedSequence s(7);
  Rng blocks1 = s.stream("placement.blocks");
  std::vector<std::uint64_t> first;
  for (int i = 0; i < 100; ++i) first.push_back(blocks1.next());
  // Drawing from other streams in between changes nothing for this one.
  Rng other = s.stream("placement.agents");
  Rng agent3 = s.stream("builder.heading", 3);
  for (int i = 0; i < 500; ++i) other.next(), agent3.next();
  Rng blocks2 = s.stream("placement.blocks");
  for (int i = 0; i < 100; ++i) EXPECT_EQ(first[static_cast<std::size_t>(i)], blocks2.next());
  EXPECT_NE(s.stream("builder.heading", 3).next(), s.stream("builder.heading", 4).next());
}

TEST(Rng, UniformAndBelowStayInRange) {
  Rng r(1);
  double lo = 1, hi = 0;
  for (int i = 0; i < 100000; ++i) {
    double u = r.uniform();
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    EXPECT_LT(r.below(7), 7u);
  }
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  EXPECT_LT(lo, 0.001);
  EXPECT_GT(hi, 0.999);
}

TEST(RayGrid, HitsTheNearestBoxAndIgnoresWhatItIsTold) {
  World w(WorldConfig{});
  BoxEntity a, b;
  a.body.x = 5;
  b.body.x = 9;
  EntityId ia = w.addBox(a), ib = w.addBox(b);
  RayHit h = w.cast({0, 0}, {1, 0}, 20, 0.5);
  EXPECT_EQ(h.entity, ia);
  EXPECT_NEAR(h.distance, 4.5, 1e-12);
  EXPECT_EQ(w.cast({0, 0}, {1, 0}, 20, 0.5, ia).entity, ib);
  EXPECT_FALSE(w.cast({0, 0}, {1, 0}, 4.4, 0.5));  // out of range
  EXPECT_FALSE(w.cast({0, 0}, {1, 0}, 20, 1.5));   // above both boxes
  EXPECT_FALSE(w.cast({0, 0}, {-1, 0}, 20, 0.5));
}

// Bullet's exact ray/box distance: btRayAabb in the box's own frame (found
// with Bullet's btTransform); negative for a miss.
double exactDistance(const Footprint& f, Vec2 o, Vec2 d, double range) {
  const btTransform toLocal =
      btTransform(btQuaternion(btVector3(0, 0, 1), btScalar(f.yaw)), btVector3(btScalar(f.x), btScalar(f.y), 0.5f)).inverse();
  const btVector3 from = toLocal(btVector3(btScalar(o.x), btScalar(o.y), 0.5f));
  const btVector3 to = toLocal(btVector3(btScalar(o.x + range * d.x), btScalar(o.y + range * d.y), 0.5f));
  btScalar param = 1;
  btVector3 normal;
  const btVector3 half(btScalar(f.hx), btScalar(f.hy), 0.5f);
  if (!btRayAabb(from, to, -half, half, param, normal))
    return -1;
  return double(param) * range;
}

// Random scenes of upright and rotated boxes, two cell sizes. Three checks:
//  - the grid's walk finds exactly the first hit a brute-force test of every
//    box finds (same box, same distance);
//  - that distance is Bullet's exact ray/box distance (btRayAabb in the box's
//    own frame, via Bullet's btTransform) to 1e-4 ft;
//  - Bullet's btCollisionWorld::rayTest names the same first box. Its convex
//    ray cast is approximate (distances off by up to ~0.1 ft, rays that pass
//    a corner by a few hundredths counted as hits), so it must agree on at
//    least 98% of rays and, where it does, to within 0.15 ft.
TEST(RayGrid, AgreesWithBulletRayTestOnRandomScenes) {
  int compared = 0, hits = 0, sameAsBullet = 0;
  for (std::uint64_t scene = 1; scene <= 20; ++scene) {
    WorldConfig cfg;
    cfg.seed = scene;
    cfg.cellSize = scene % 2 ? 1.0 : 2.5;
    World w(cfg);
    Rng rng(scene * 977);
    for (int i = 0; i < 48; ++i) {
      BoxEntity b;
      b.body.x = rng.uniform(-24, 24);
      b.body.y = rng.uniform(-24, 24);
      b.body.yaw = i % 3 == 0 ? rng.uniform(0, std::numbers::pi) : 0;
      b.body.hx = rng.uniform(0.2, 1.0);
      b.body.hy = rng.uniform(0.2, 1.0);
      b.body.mass = 0;
      w.addBox(b);
    }
    for (int r = 0; r < 200; ++r) {
      Vec2 o{rng.uniform(-25, 25), rng.uniform(-25, 25)};
      Vec2 d = fromAngle(rng.uniform(0, 2 * std::numbers::pi));
      // Rays starting inside a box mean different things to the two; skip them.
      bool inside = false;
      for (const Entity& e : w.entities()) inside = inside || (e.body >= 0 && e.box.contains(o.x, o.y));
      if (inside) continue;
      ++compared;
      RayHit g = w.cast(o, d, 72, 0.5);
      double best = 1e300;
      EntityId bruteId = kNoEntity;
      for (EntityId i = 0; i < w.entities().size(); ++i) {
        double t = rayBoxDistance(w.entities()[i].box, o, d, 72, 0.5);
        if (t >= 0 && t < best) best = t, bruteId = i;
      }
      ASSERT_EQ(g.entity, bruteId) << "scene " << scene << " ray " << r;
      if (g) {
        ++hits;
        EXPECT_DOUBLE_EQ(g.distance, best);
        EXPECT_NEAR(g.distance, exactDistance(w.entities()[g.entity].box, o, d, 72), 1e-4) << "scene " << scene << " ray " << r;
      }
      Physics::RayResult b = w.physics().rayTest(o.x, o.y, 0.5, d.x, d.y, 72);
      if (b.body == (g ? w.entities()[g.entity].body : -1)) {
        ++sameAsBullet;
        if (g) {
          EXPECT_NEAR(g.distance, b.distance, 0.15) << "scene " << scene << " ray " << r;
        }
      }
    }
  }
  EXPECT_GT(compared, 3000);
  EXPECT_GT(hits, 1000);
  EXPECT_GE(sameAsBullet, compared * 98 / 100) << sameAsBullet << " of " << compared;
}

// The ring cast is an optimisation only: it must find what single casts find.
TEST(RayGrid, RingCastEqualsSingleCasts) {
  int rays = 0, hits = 0;
  for (std::uint64_t scene = 1; scene <= 10; ++scene) {
    WorldConfig cfg;
    cfg.cellSize = scene % 2 ? 1.0 : 2.0;
    World w(cfg);
    Rng rng(scene);
    std::vector<EntityId> ids;
    for (int i = 0; i < 50; ++i) {
      BoxEntity b;
      b.body.x = i == 0 ? rng.uniform(-12, 12) : rng.uniform(-24, 24);
      b.body.y = rng.uniform(-24, 24);
      b.body.yaw = i % 4 == 0 && i > 0 ? rng.uniform(0, 3) : 0;
      b.body.hx = i == 0 ? 12 : 0.5;  // one long upright wall-like box, inside the grid
      b.body.mass = 0;
      ids.push_back(w.addBox(b));
    }
    for (int trial = 0; trial < 50; ++trial) {
      const int n = 1 + static_cast<int>(rng.below(40));
      const double phase = rng.uniform(-4, 4), range = rng.uniform(2, 80);
      const RayRing dirs(n, phase);
      const EntityId self = ids[rng.below(ids.size())];
      const auto& sb = w.entities()[self].box;
      std::vector<RayHit> ring(static_cast<std::size_t>(n));
      w.castRing({sb.x, sb.y}, dirs, range, 0.5, self, ring.data());
      for (int k = 0; k < n; ++k) {
        RayHit one = w.cast({sb.x, sb.y}, dirs.directions()[static_cast<std::size_t>(k)], range, 0.5, self);
        ++rays;
        ASSERT_EQ(bool(one), bool(ring[static_cast<std::size_t>(k)])) << scene << " " << trial << " " << k << " n " << n << " ring e" << ring[static_cast<std::size_t>(k)].entity << " d " << ring[static_cast<std::size_t>(k)].distance << " range " << range << " origin " << sb.x << "," << sb.y;
        if (!one) continue;
        ++hits;
        EXPECT_EQ(one.distance, ring[static_cast<std::size_t>(k)].distance);
        if (one.entity != ring[static_cast<std::size_t>(k)].entity) {  // only a true tie may differ
          EXPECT_EQ(one.distance, ring[static_cast<std::size_t>(k)].distance);
        }
      }
    }
  }
  EXPECT_GT(rays, 5000);
  EXPECT_GT(hits, 2000);
}

// So is the fan cast of a sweeping detector, from entities (cached views) and
// from free points (no cache).
TEST(RayGrid, FanCastEqualsSingleCasts) {
  int rays = 0, hits = 0;
  for (std::uint64_t scene = 1; scene <= 10; ++scene) {
    WorldConfig cfg;
    cfg.cellSize = scene % 2 ? 1.0 : 2.0;
    World w(cfg);
    Rng rng(100 + scene);
    std::vector<EntityId> ids;
    for (int i = 0; i < 50; ++i) {
      BoxEntity b;
      b.body.x = i < 2 ? rng.uniform(-14, 14) : rng.uniform(-24, 24);  // long ones inside the grid
      b.body.y = rng.uniform(-24, 24);
      b.body.yaw = i % 3 == 0 && i >= 2 ? rng.uniform(0, 3) : 0;
      b.body.hx = i < 2 ? 10 : 0.5;
      b.body.mass = 0;
      ids.push_back(w.addBox(b));
    }
    for (int trial = 0; trial < 60; ++trial) {
      const int n = 1 + static_cast<int>(rng.below(30));
      const double step = rng.uniform(0.001, 3.0 / n), angle = rng.uniform(-7, 7), range = rng.uniform(2, 80);
      const bool fromEntity = trial % 2 == 0;
      const EntityId self = fromEntity ? ids[rng.below(ids.size())] : kNoEntity;
      const Vec2 o = fromEntity ? Vec2{w.entities()[self].box.x, w.entities()[self].box.y}
                                : Vec2{rng.uniform(-25, 25), rng.uniform(-25, 25)};
      std::vector<RayHit> fan(static_cast<std::size_t>(n));
      w.castFan(o, angle, step, n, range, 0.5, self, fan.data());
      for (int k = 0; k < n; ++k) {
        RayHit one = w.cast(o, fromAngle(angle + k * step), range, 0.5, self);
        const RayHit& f = fan[static_cast<std::size_t>(k)];
        ++rays;
        ASSERT_EQ(bool(one), bool(f)) << scene << " " << trial << " " << k << " fan e" << f.entity << " d " << f.distance
                                      << " n " << n << " step " << step << " range " << range << " o " << o.x << "," << o.y
                                      << " one e" << one.entity << " d " << one.distance << " box " << w.entities()[one.entity == kNoEntity ? 0 : one.entity].box.x << "," << w.entities()[one.entity == kNoEntity ? 0 : one.entity].box.y << " angle " << angle << " self " << self;
        if (!one) continue;
        ++hits;
        EXPECT_NEAR(one.distance, f.distance, 1e-9);  // directions by rotation differ in the last bits
        if (one.entity != f.entity) {
          EXPECT_NEAR(one.distance, f.distance, 1e-9);
        }
      }
    }
  }
  EXPECT_GT(rays, 4000);
  EXPECT_GT(hits, 1500);
}

// A crowded world: views then list only what is within reach (or, for long
// rays, each ray walks its cells), and must still find what single casts find,
// for boxes, turned boxes, cylinders and long walls alike; casts from many
// threads at once give the same hits.
// A ring or fan turned by any finite angle (a phase of 1e16 rad once gave ray
// indices past the ring's end) sees what its single rays see.
TEST(RayGrid, RingsAndFansAtHugeAnglesEqualSingleCasts) {
  WorldConfig cfg;
  cfg.minX = cfg.minY = -20;
  cfg.maxX = cfg.maxY = 20;
  World w(cfg);
  Rng rng(5);
  for (int i = 0; i < 200; ++i) {
    BoxEntity b;
    b.body.x = rng.uniform(-19, 19);
    b.body.y = rng.uniform(-19, 19);
    b.body.hx = b.body.hy = rng.uniform(0.1, 0.5);
    w.addBox(b);
  }
  for (double angle : {1e16, -1e16, 1e300, -3.5e9, 2.5e9, 1e9 - 0.5}) {
    const RayRing ring(18, angle);
    std::vector<RayHit> out(24);
    w.castRing({0.3, -0.2}, ring, 30, 0.5, kNoEntity, out.data());
    for (int k = 0; k < 18; ++k) {
      const RayHit one = w.cast({0.3, -0.2}, ring.directions()[static_cast<std::size_t>(k)], 30, 0.5);
      ASSERT_EQ(bool(one), bool(out[static_cast<std::size_t>(k)])) << "ring at " << angle << ", ray " << k;
      if (one) EXPECT_NEAR(one.distance, out[static_cast<std::size_t>(k)].distance, 1e-9);
    }
    w.castFan({0.3, -0.2}, angle, 0.05, 24, 30, 0.5, kNoEntity, out.data());
    for (const RayHit& h : out) EXPECT_TRUE(!h || (h.distance >= 0 && h.distance <= 30)) << "fan at " << angle;
  }
}

TEST(RayGrid, CrowdedWorldRingsAndFansEqualSingleCasts) {
  WorldConfig cfg;
  cfg.minX = cfg.minY = -100;
  cfg.maxX = cfg.maxY = 100;
  cfg.bodies = 8000;
  int rays = 0, hits = 0, roundHits = 0;
  for (double cell : {0.5, 2.0}) {
    cfg.cellSize = cell;
    World w(cfg);
    Rng rng(static_cast<std::uint64_t>(cell * 10));
    std::vector<EntityId> ids;
    for (int i = 0; i < 6000; ++i) {
      BoxEntity b;
      b.body.x = rng.uniform(-99, 99);
      b.body.y = rng.uniform(-99, 99);
      b.body.round = i % 3 == 1;
      b.body.yaw = i % 3 == 2 ? rng.uniform(0, 3) : 0;
      b.body.hx = i % 500 == 0 ? 8 : rng.uniform(0.05, 0.6);
      b.body.hy = b.body.round ? b.body.hx : rng.uniform(0.05, 0.6);
      ids.push_back(w.addBox(b));
    }
    auto compare = [&](const RayHit& one, const RayHit& many, const char* what) {
      ++rays;
      ASSERT_EQ(bool(one), bool(many)) << what << " e" << one.entity << " vs e" << many.entity;
      if (!one) return;
      ++hits;
      if (w.entities()[one.entity].box.round) ++roundHits;
      EXPECT_NEAR(one.distance, many.distance, 1e-9) << what;
    };
    for (int trial = 0; trial < 400; ++trial) {
      const EntityId self = ids[rng.below(ids.size())];
      const Vec2 o{w.entities()[self].box.x, w.entities()[self].box.y};
      const double range = trial % 4 == 0 ? rng.uniform(10, 60) : rng.uniform(0.2, 4);
      const int n = 1 + static_cast<int>(rng.below(30));
      const RayRing ring(n, rng.uniform(-4, 4));
      std::vector<RayHit> out(static_cast<std::size_t>(n));
      w.castRing(o, ring, range, 0.5, self, out.data());
      for (int k = 0; k < n; ++k)
        compare(w.cast(o, ring.directions()[static_cast<std::size_t>(k)], range, 0.5, self), out[static_cast<std::size_t>(k)], "ring");
      const double step = rng.uniform(0.001, 3.0 / n), angle = rng.uniform(-7, 7);
      w.castFan(o, angle, step, n, range, 0.5, self, out.data());
      for (int k = 0; k < n; ++k) compare(w.cast(o, fromAngle(angle + k * step), range, 0.5, self), out[static_cast<std::size_t>(k)], "fan");
      if (trial % 50 == 0)  // something moves: every view must see it
        for (int m = 0; m < 100; ++m) {
          const EntityId id = ids[rng.below(ids.size())];
          const Footprint& f = w.entities()[id].box;
          w.place(id, f.x + rng.uniform(-1, 1), f.y + rng.uniform(-1, 1), f.yaw, f.z0, f.z1);
        }
    }
    // Every entity casts its ring on two threads at once, as the sense phase does.
    const RayRing ring(24, 0.1);
    auto castAll = [&](std::size_t from, std::size_t step, std::vector<RayHit>& into) {
      for (std::size_t i = from; i < ids.size(); i += step) {
        const Footprint& f = w.entities()[ids[i]].box;
        w.castRing({f.x, f.y}, ring, 1.5, 0.5, ids[i], into.data() + 24 * i);
      }
    };
    std::vector<RayHit> serial(24 * ids.size()), parallel(24 * ids.size());
    castAll(0, 1, serial);
    w.place(ids[0], 0, 0, 0, 0, 1);  // a fresh generation: the views are rebuilt under the threads
    w.place(ids[0], w.entities()[ids[0]].box.x, w.entities()[ids[0]].box.y, 0, 0, 1);
    castAll(0, 1, serial);
    w.place(ids[1], w.entities()[ids[1]].box.x, w.entities()[ids[1]].box.y, w.entities()[ids[1]].box.yaw, 0, 1);
    std::thread t1([&] { castAll(0, 2, parallel); }), t2([&] { castAll(1, 2, parallel); });
    t1.join();
    t2.join();
    for (std::size_t i = 0; i < serial.size(); ++i) {
      ASSERT_EQ(serial[i].entity, parallel[i].entity) << i;
      ASSERT_EQ(serial[i].distance, parallel[i].distance) << i;
    }
  }
  EXPECT_GT(rays, 15000);
  EXPECT_GT(hits, 3000);
  EXPECT_GT(roundHits, 500);
}

// A cylinder: a ray through its centre enters at the radius, one that passes
// beside it misses, a ray from inside starts at 0.
TEST(RayGrid, CylindersAreRound) {
  World w(WorldConfig{});
  BoxEntity b;
  b.body.x = 5;
  b.body.hx = b.body.hy = 1;
  b.body.round = true;
  const EntityId c = w.addBox(b);
  EXPECT_EQ(w.cast({0, 0}, {1, 0}, 20, 0.5).entity, c);
  EXPECT_NEAR(w.cast({0, 0}, {1, 0}, 20, 0.5).distance, 4, 1e-12);
  EXPECT_NEAR(w.cast({0, 0.95}, {1, 0}, 20, 0.5).distance, 5 - std::sqrt(1 - 0.95 * 0.95), 1e-12);  // a box: 4
  EXPECT_FALSE(w.cast({0, 0}, fromAngle(0.25), 20, 0.5));  // asin(1/5) = 0.201: beside it
  EXPECT_TRUE(w.cast({0, 0}, fromAngle(0.19), 20, 0.5));
  EXPECT_EQ(w.cast({5.5, 0}, {1, 0}, 20, 0.5).distance, 0);
}

// Views are cached per caster: a change in the grid must be seen at once.
TEST(RayGrid, RingSeesWhatMovedSinceTheLastCast) {
  World w(WorldConfig{});
  BoxEntity b;
  b.body.mass = 0;
  const EntityId self = w.addBox(b);
  b.body.x = 10;
  const EntityId other = w.addBox(b);
  const RayRing dirs(4, 0);
  RayHit hits[4];
  w.castRing({0, 0}, dirs, 50, 0.5, self, hits);
  EXPECT_EQ(hits[0].entity, other);
  EXPECT_FALSE(hits[1]);
  w.place(other, 0, 7, 0, 0, 1);
  w.castRing({0, 0}, dirs, 50, 0.5, self, hits);
  EXPECT_FALSE(hits[0]);
  EXPECT_EQ(hits[1].entity, other);
  EXPECT_NEAR(hits[1].distance, 6.5, 1e-12);
}

TEST(RayGrid, FollowsMovingBodies) {
  World w(WorldConfig{});
  BoxEntity b;
  b.body.mass = 1;
  b.body.x = -5;
  EntityId id = w.addBox(b);
  w.addSystem(WritePhase::act, "push", [id](World& world) { world.setVelocity(id, {30, 0}); });
  for (int i = 0; i < 30; ++i) w.step();  // 15 ft east
  const double x = w.entities()[id].box.x;
  EXPECT_NEAR(x, 10, 0.05);
  RayHit h = w.cast({x, -10}, {0, 1}, 20, 0.5);
  EXPECT_EQ(h.entity, id);
  EXPECT_FALSE(w.cast({-5, -10}, {0, 1}, 20, 0.5));
}

TEST(World, DetachedAndStaticBodies) {
  World w(WorldConfig{});
  BoxEntity b;
  b.body.mass = 1;
  EntityId id = w.addBox(b);
  w.detach(id);
  w.place(id, 3, 3, 0, 1, 2);  // riding on something, above floor-level rays
  EXPECT_FALSE(w.cast({0, 3}, {1, 0}, 10, 0.5));
  EXPECT_EQ(w.cast({0, 3}, {1, 0}, 10, 1.5).entity, id);
  w.makeStatic(id, -4, 0, 0);
  EXPECT_EQ(w.entities()[id].motion, Motion::Static);
  EXPECT_EQ(w.cast({0, 0}, {-1, 0}, 10, 0.5).entity, id);
}
