// Incremental frames (only the changed rectangles redrawn) against whole
// redraws of the same running world: every pixel of every picture equal, in
// each camera and sample count, while far less than the picture is redrawn.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "scenario_worlds.h"
#include "ves/render/renderer.h"

using namespace ves;

namespace {

std::unique_ptr<plugin::Simulation> thesis(int agents) {
  return tests::world("thesis-testcase.xml", {"agents.count=" + std::to_string(agents)});
}

struct Case {
  const char* name;
  const char* camera;
  int width, height, msaa;
  bool shadows;
  const char* overlays;
};

// Renders `frames` pictures, a few simulation steps apart, both ways.
// Returns the mean share the incremental renderer redrew (and in
// `shadowShare` the mean share of its shadow map).
double compare(const Case& c, int frames, int stepsBetween, double* shadowShare = nullptr) {
  auto sim = thesis(24);
  for (int i = 0; i < 400; ++i) sim->step();  // agents carrying, blocks being attached
  render::RenderOptions o;
  o.camera = render::CameraSpec::parse(c.camera);
  o.setSize(c.width, c.height);
  o.setMsaa(c.msaa);
  o.shadows = c.shadows;
  o.parseOverlays(c.overlays);
  render::RenderOptions whole = o;
  whole.incremental = false;
  render::Renderer inc(o), full(whole);
  double share = 0, shadow = 0;
  const double placedBefore = tests::metricNow(*sim, "blocks_placed");
  for (int f = 0; f < frames; ++f) {
    for (int s = 0; s < stepsBetween && !sim->completed(); ++s) sim->step();
    const render::Image& a = inc.render(*sim);
    const render::Image& b = full.render(*sim);
    EXPECT_DOUBLE_EQ(full.redrawnShare(), 1.0);
    EXPECT_DOUBLE_EQ(full.shadowMapRedrawnShare(), c.shadows && std::string(c.camera) != "top" ? 1.0 : 0.0);
    if (f > 0) share += inc.redrawnShare();
    if (f > 0) shadow += inc.shadowMapRedrawnShare();
    if (a.rgba != b.rgba) {
      std::size_t i = 0;
      while (a.rgba[i] == b.rgba[i]) ++i;
      const std::size_t px = i / 4;
      ADD_FAILURE() << c.name << ": picture " << f << " differs first at pixel (" << px % std::size_t(a.width) << ", "
                    << px / std::size_t(a.width) << ")";
      return 1;
    }
  }
  EXPECT_GT(tests::metricNow(*sim, "blocks_placed"), placedBefore) << c.name << ": no block attached while compared";
  if (shadowShare) *shadowShare = shadow / (frames - 1);
  return share / (frames - 1);
}

class IncrementalRenderTest : public ::testing::Test {
 protected:
  void SetUp() override { unsetenv("DISPLAY"); }
};

}  // namespace

TEST_F(IncrementalRenderTest, TopViewPicturesEqualWholeRedraws) {
  EXPECT_LT(compare({"top 4x", "top", 640, 480, 4, true, ""}, 60, 5), 0.25);
  EXPECT_LT(compare({"top no AA, legend", "top", 400, 300, 0, true, "legend,dataline"}, 40, 5), 0.6);
  EXPECT_LT(compare({"top 3x3 supersampled", "top", 240, 180, 8, true, ""}, 30, 5), 0.45);
}

TEST_F(IncrementalRenderTest, ShadowedPerspectivePicturesEqualWholeRedraws) {
  double shadow = 1;
  EXPECT_LT(compare({"perspective 4x shadows", "perspective", 640, 480, 4, true, ""}, 50, 5, &shadow), 0.35);
  EXPECT_GT(shadow, 0.0);
  EXPECT_LT(shadow, 0.35) << "the shadow map is redrawn only where its casters moved";
  EXPECT_LT(compare({"perspective no AA, no shadows", "perspective:az=120,el=55", 400, 300, 0, false, "legend"}, 40, 5), 0.5);
}

// A camera that moves redraws every picture whole, but its shadow map only
// where casters moved: still the pixels of a whole redraw.
TEST_F(IncrementalRenderTest, AFollowingCameraRedrawsOnlyTheShadowMapsChanges) {
  double shadow = 1;
  EXPECT_DOUBLE_EQ(compare({"follow 4x shadows", "follow:2", 320, 240, 4, true, ""}, 30, 5, &shadow), 1.0);
  EXPECT_GT(shadow, 0.0);
  EXPECT_LT(shadow, 0.35);
}

// What cannot be bounded (lines that move) is redrawn whole, and still equal.
TEST_F(IncrementalRenderTest, MovingOverlaysRedrawEverything) {
  EXPECT_DOUBLE_EQ(compare({"top rays", "top", 320, 240, 4, true, "rays:3,ids"}, 15, 3), 1.0);
}
