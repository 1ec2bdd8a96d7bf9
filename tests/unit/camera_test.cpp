// The camera sensor, as ves-unit would see it: this test links no render
// library, so OpenSceneGraph and OSMesa are in the process only if the camera
// plugin opened them, and only when a scenario uses a camera.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "scenario_worlds.h"

using namespace ves;

namespace {

std::unique_ptr<plugin::Simulation> load(const std::string& scenario, int agents, int threads = 1) {
  return tests::world(scenario, {"agents.count=" + std::to_string(agents), "run.threads=" + std::to_string(threads)});
}

bool mapped(const std::string& library) {
  std::ifstream maps("/proc/self/maps");
  std::stringstream all;
  all << maps.rdbuf();
  return all.str().find(library) != std::string::npos;
}

}  // namespace

// One test, in this order: once a camera has opened the render library it stays.
TEST(CameraSensor, OpensTheRenderLibraryOnlyWhenUsedAndFindsBlocks) {
  auto ray = load("thesis-testcase.xml", 4);
  for (int i = 0; i < 30; ++i) ray->step();
  EXPECT_FALSE(mapped("libOSMesa")) << "a run without a camera loaded OSMesa";
  EXPECT_FALSE(mapped("libosg")) << "a run without a camera loaded OpenSceneGraph";

  auto cam = load("thesis-camera.xml", 4);
  EXPECT_TRUE(mapped("libOSMesa"));
  EXPECT_TRUE(mapped("libosgViewer"));
  const plugin::DetectorSensor* blocks = cam->agents()[0].sensor<plugin::DetectorSensor>("block");
  ASSERT_NE(blocks, nullptr);
  bool found = false;
  for (int i = 0; i < 600 && !found; ++i) {
    cam->step();
    if (auto d = blocks->detection()) {
      found = true;
      const core::Entity& e = cam->world().entities()[d->entity];
      EXPECT_TRUE(e.colour.near(core::Colour{1, 1, 1, 1}, 0.1f)) << "the block camera locked on to something not white";
      EXPECT_LE(d->distance, 70.0);
    }
  }
  EXPECT_TRUE(found) << "agent 0's camera saw no free block in 600 frames";

  // The same seed gives the same course, whatever the thread count.
  auto a = load("thesis-camera.xml", 4, 1), b = load("thesis-camera.xml", 4, 2);
  ASSERT_EQ(b->threads(), 2);
  for (int i = 0; i < 900; ++i) a->step(), b->step();
  for (std::size_t k = 0; k < a->agents().size(); ++k) {
    EXPECT_EQ(a->agents()[k].position(a->world()).x, b->agents()[k].position(b->world()).x);
    EXPECT_EQ(a->agents()[k].position(a->world()).y, b->agents()[k].position(b->world()).y);
  }
}
