// A world split into physics regions (strips, each its own Bullet world):
// bodies cross borders, meet across them, stop at static bodies of the other
// strip, and step the same whatever runs the strips.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <thread>
#include <vector>

#include "ves/core/world.h"

using namespace ves::core;

namespace {
WorldConfig twoStrips() {
  WorldConfig c;  // x from -25.5 to 25.5: the border is at x = 0
  c.physicsRegions = 2;
  return c;
}

EntityId box(World& w, double x, double y, double mass) {
  BoxEntity b;
  b.body.x = x;
  b.body.y = y;
  b.body.mass = mass;
  return w.addBox(b);
}

void run(World& w, int frames, const std::vector<std::pair<EntityId, Vec2>>& pushes) {
  for (int f = 0; f < frames; ++f) {
    for (auto [id, v] : pushes) w.setVelocity(id, v);
    w.step();
  }
}
}  // namespace

TEST(PhysicsRegions, ABodyCrossesTheBorderAndKeepsGoing) {
  World w(twoStrips());
  EXPECT_EQ(w.physics().regions(), 2);
  const EntityId a = box(w, -3, 0, 1);
  run(w, 120, {{a, {3, 0}}});  // 3 ft/s for 2 s: from -3 to 3, through the border
  EXPECT_NEAR(w.entities()[a].box.x, 3.0, 0.05);
  EXPECT_NEAR(w.entities()[a].box.y, 0.0, 1e-6);
  EXPECT_EQ(w.cast({10, 0}, {-1, 0}, 20, 0.5).entity, a);  // the grid follows it too
}

TEST(PhysicsRegions, BodiesMeetAcrossTheBorderAndNeverOverlap) {
  World w(twoStrips());
  const EntityId a = box(w, -3, 0, 1), b = box(w, 3, 0.2, 1);
  // Unit squares whose centres are nearer than 1 overlap (each holds a disc
  // of radius 0.5), whatever their yaw.
  double nearest = 1e9;
  for (int f = 0; f < 240; ++f) {  // they would meet at the border after 1 s
    w.setVelocity(a, {3, 0});
    w.setVelocity(b, {-3, 0});
    w.step();
    const auto& p = w.entities()[a].box;
    const auto& q = w.entities()[b].box;
    nearest = std::min(nearest, std::hypot(p.x - q.x, p.y - q.y));
    EXPECT_TRUE(p.x < 0 || q.x > 0 || std::abs(p.y - q.y) >= 0.9) << "frame " << f << ": they passed through";
  }
  EXPECT_GT(nearest, 0.9);  // barely penetrating
  EXPECT_LT(nearest, 1.2);  // but they did meet
}

TEST(PhysicsRegions, StaticBodiesStopBodiesOfTheOtherStrip) {
  World w(twoStrips());
  const EntityId wall = box(w, 0.6, 0, 0);  // home in the right strip, reaching to x = 0.1
  const EntityId a = box(w, -4, 0, 1);       // in the left strip, driving at it
  run(w, 180, {{a, {3, 0}}});
  EXPECT_LT(w.entities()[a].box.x, -0.3);  // stopped at the wall's face (0.1 - 0.5)
  EXPECT_GT(w.entities()[a].box.x, -0.6);
  // A block attached (made static) in one strip stops bodies of the other.
  const EntityId block = box(w, 8, 8, 1);
  w.makeStatic(block, -0.4, 6, 0);
  const EntityId c = box(w, 4, 6, 1);
  run(w, 180, {{c, {-3, 0}}});
  EXPECT_GT(w.entities()[c].box.x, 0.5);
  EXPECT_LT(w.entities()[c].box.x, 0.75);
  EXPECT_EQ(w.cast({-10, 0}, {1, 0}, 20, 0.5).entity, a);
  EXPECT_EQ(w.physics().rayTest(10, 0, 0.5, -1, 0, 20).body, w.entities()[wall].body);
  EXPECT_FALSE(w.physics().checkpointProblem().empty());
}

TEST(PhysicsRegions, StripsStepTheSameWhateverRunsThem) {
  auto crowd = [](bool threaded) {
    WorldConfig c;
    c.physicsRegions = 5;
    auto w = std::make_unique<World>(c);
    if (threaded)  // strips stepped on their own threads, started in reverse order
      w->setForEach([](std::size_t n, const std::function<void(std::size_t)>& f) {
        std::vector<std::thread> ts;
        for (std::size_t i = n; i-- > 0;) ts.emplace_back([&f, i] { f(i); });
        for (auto& t : ts) t.join();
      });
    std::vector<EntityId> ids;
    for (int i = 0; i < 300; ++i) ids.push_back(box(*w, -20 + (i % 20) * 2.0, -20 + (i / 20) * 2.5, 1));
    for (int f = 0; f < 400; ++f) {
      for (std::size_t k = 0; k < ids.size(); ++k) {
        const double t = 0.01 * f + 0.37 * double(k);
        w->setVelocity(ids[k], {4 * std::cos(t), 4 * std::sin(1.3 * t)});
      }
      w->step();
    }
    std::vector<double> poses;
    for (EntityId id : ids) {
      poses.push_back(w->entities()[id].box.x);
      poses.push_back(w->entities()[id].box.y);
      poses.push_back(w->entities()[id].box.yaw);
    }
    return std::make_pair(poses, w->physics().contactPoints());
  };
  const auto [serial, contactsSerial] = crowd(false);
  const auto [threaded, contactsThreaded] = crowd(true);
  EXPECT_EQ(serial, threaded);  // bit for bit
  EXPECT_EQ(contactsSerial, contactsThreaded);
  EXPECT_GT(contactsSerial, 0);  // a crowd that touches
}
