// The 2008 plugin's rules as named options of the construction world, the
// builder and the colour detector (REFERENCE §2b): the start placement, the
// slow zone only at the site, and a site target that lives for one trip.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "scenario_worlds.h"
#include "ves/plugin/sensor.h"

using namespace ves;

namespace {

// Every moving body at frame 0: the free blocks and the agents.
std::vector<core::Vec2> startPositions(const plugin::Simulation& sim) {
  std::vector<core::Vec2> out;
  for (const core::Entity& e : sim.world().entities())
    if (e.motion == core::Motion::Dynamic) out.push_back({e.box.x, e.box.y});
  return out;
}

}  // namespace

TEST(Rules2008, PlacementOnTheHalfFootGridOutsideTheKeepOutApart) {
  for (int seed = 1; seed <= 6; ++seed) {
    auto sim = tests::world("thesis-testcase.xml", {"world.placement=2008", "run.seed=" + std::to_string(seed)});
    const std::vector<core::Vec2> p = startPositions(*sim);
    ASSERT_EQ(p.size(), 48u);
    for (std::size_t i = 0; i < p.size(); ++i) {
      for (double c : {p[i].x, p[i].y}) {
        EXPECT_NEAR(2 * c, std::round(2 * c), 1e-9) << "on the 0.5 ft grid: " << c;
        EXPECT_LE(std::fabs(c), 20.5 + 1e-9);
      }
      EXPECT_FALSE(std::fabs(p[i].x) < 5.1 && std::fabs(p[i].y) < 5.1) << p[i].x << "," << p[i].y << " in the keep-out square";
      for (std::size_t j = 0; j < i; ++j)
        EXPECT_FALSE(std::fabs(p[i].x - p[j].x) < 1.1 && std::fabs(p[i].y - p[j].y) < 1.1) << "bodies " << i << " and " << j;
    }
  }
  // The plugin's default, uniform placement is not on that grid (so the test above can fail).
  auto uniform = tests::world("thesis-testcase.xml", {"world.placement=uniform"});
  int offGrid = 0;
  for (core::Vec2 q : startPositions(*uniform)) offGrid += std::fabs(2 * q.x - std::round(2 * q.x)) > 1e-6;
  EXPECT_GT(offGrid, 40);
}

TEST(Rules2008, PlacementRefusesWhatItsGridCannotHold) {
  EXPECT_THROW(tests::world("thesis-testcase.xml", {"world.placement=2008", "world.arena-width=30"}), open::DocumentError);
  EXPECT_THROW(tests::world("cross-41.xml", {"world.placement=2008"}), open::DocumentError);  // the cross reaches past 5.1 ft
}

// slow-zone="site": full speed all the way to a free block; the default slows
// (straight at it) on the final approach.
TEST(Rules2008, NoSlowDownOnTheWayToAFreeBlock) {
  for (const char* zone : {"site", "site-and-blocks"}) {
    auto sim = tests::world("thesis-testcase.xml", {"agents.count=1", std::string("agents.controller.slow-zone=") + zone,
                                                    "agents.controller.slow-radius=1.614", "run.seed=3"});
    int fetching = 0, slow = 0;
    for (int f = 0; f < 6000 && !sim->completed(); ++f) {
      sim->step();
      const plugin::Agent& a = sim->agents()[0];
      if (a.mode != "fetch") continue;
      ++fetching;
      slow += a.commandedVelocity().length() < 3.9;
    }
    ASSERT_GT(fetching, 100) << zone;
    if (std::string(zone) == "site") EXPECT_EQ(slow, 0) << "frames slower than 4 ft/s while fetching";
    else EXPECT_GT(slow, 0) << "the default slows near a block";
  }
}

// target-rule="trip": each carry starts with a fresh sweep; "track" keeps the
// last trip's docking block. Counted at the first frame of each carry: is the
// site detector's target still the one it had at the end of the last carry?
TEST(Rules2008, AFreshSiteSweepAfterEachPickUp) {
  std::map<std::string, double> kept;
  for (const char* rule : {"trip", "track"}) {
    auto sim = tests::world("thesis-testcase.xml", {"agents.count=4", std::string("agents.sensor[site].target-rule=") + rule, "run.seed=5"});
    std::vector<core::EntityId> lastTarget(4, core::kNoEntity);
    std::vector<bool> wasHolding(4, false);
    int carries = 0, same = 0;
    for (int f = 0; f < 20000 && !sim->completed(); ++f) {
      sim->step();
      for (const plugin::Agent& a : sim->agents()) {
        const auto i = static_cast<std::size_t>(a.index());
        const bool holding = a.requireSensor<plugin::BinarySensor>("hold", "test").active();
        const auto det = a.requireSensor<plugin::DetectorSensor>("site", "test").detection();
        if (holding && !wasHolding[i] && lastTarget[i] != core::kNoEntity) {
          ++carries;
          same += det && det->entity == lastTarget[i];
        }
        if (holding && det) lastTarget[i] = det->entity;
        wasHolding[i] = holding;
      }
    }
    ASSERT_GT(carries, 10) << rule;
    kept[rule] = double(same) / carries;
  }
  EXPECT_GT(kept["track"], 0.8) << "the current rule keeps the docking block across the fetch";
  EXPECT_LT(kept["trip"], 0.5) << "the 2008 rule sweeps afresh";
}
