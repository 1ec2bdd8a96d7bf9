// Renders known worlds off-screen (no DISPLAY) and checks what is drawn where:
// pixel colours at the projected positions of blocks, agents and the floor.
#include <gtest/gtest.h>

#include <cstdlib>

#include "ves/open/document_reader.h"
#include "ves/open/scenario_loader.h"
#include "ves/plugin/loader.h"
#include "ves/plugin/simulation.h"
#include "ves/render/renderer.h"

using namespace ves;

namespace {

const plugin::Registry& registry() {
  static plugin::Registry r = [] {
    plugin::Registry reg;
    plugin::Loader(plugin::Loader::defaultDirectories()).loadAll(reg);
    return reg;
  }();
  return r;
}

open::Scenario thesisScenario(int agents = 2) {
  static open::DocumentReader reader(open::defaultSchemaFile());
  return open::loadScenario(reader, std::string(VES_SOURCE_DIR) + "/xml/scenarios/thesis-testcase.xml",
                            {"agents.count=" + std::to_string(agents)});
}

std::unique_ptr<plugin::Simulation> thesis(int agents) {
  static open::DocumentReader reader(open::defaultSchemaFile());
  open::Scenario s = open::loadScenario(reader, std::string(VES_SOURCE_DIR) + "/xml/scenarios/thesis-testcase.xml",
                                        {"agents.count=" + std::to_string(agents)});
  return std::make_unique<plugin::Simulation>(s, registry());
}

struct Rgb {
  double r, g, b;
};

Rgb at(const render::Image& img, core::Vec2 p) {
  const std::uint8_t* px = img.pixel(static_cast<int>(p.x), static_cast<int>(p.y));
  return {px[0] / 255.0, px[1] / 255.0, px[2] / 255.0};
}

class RenderTest : public ::testing::Test {
 protected:
  void SetUp() override { unsetenv("DISPLAY"); }  // proof that no X server is involved
};

}  // namespace

TEST_F(RenderTest, TopViewShowsBlocksAgentsAndFloorInTheirColours) {
  auto sim = thesis(6);
  for (int i = 0; i < 30; ++i) sim->step();
  render::RenderOptions o;
  render::Renderer r(o);
  const render::Image& img = r.render(*sim);
  ASSERT_EQ(img.width, 640);
  ASSERT_EQ(img.height, 480);
  const core::World& w = sim->world();
  int agents = 0, freeBlocks = 0;
  for (const plugin::Agent& a : sim->agents()) {
    const core::Footprint& f = w.entities()[a.body()].box;
    const core::Vec2 back = core::Vec2{f.x, f.y} - a.command.velocity.normalized() * 0.3;  // off the heading tick
    auto p = r.project(back.x, back.y, f.z1);
    if (!p || p->y > img.height - 28) continue;  // not under the HUD line
    Rgb c = at(img, *p);
    EXPECT_GT(c.r, 0.6) << "agent " << a.index();
    EXPECT_LT(c.g, 0.3) << "agent " << a.index();
    EXPECT_LT(c.b, 0.3) << "agent " << a.index();
    ++agents;
  }
  const auto& store = w.entities();
  for (core::EntityId id = 0; id < store.size(); ++id) {
    const core::Entity& e = store[id];
    if (!(e.colour == core::Colour{1, 1, 1, 1}) || e.motion != core::Motion::Dynamic) continue;  // free blocks
    auto p = r.project(e.box.x, e.box.y, e.box.z1);
    if (!p || p->y > img.height - 28) continue;
    Rgb c = at(img, *p);
    EXPECT_GT(std::min({c.r, c.g, c.b}), 0.75) << "free block " << id;
    ++freeBlocks;
  }
  EXPECT_GE(agents, 4);
  EXPECT_GE(freeBlocks, 15);
  // The seed (dark grey, with a black mark in the middle): sample off the mark.
  auto seed = r.project(0.35, 0.35, 1.0);
  ASSERT_TRUE(seed);
  Rgb s = at(img, *seed);
  EXPECT_LT(std::max({s.r, s.g, s.b}), 0.35);
  // Empty shape cells are shaded lighter than the rest of the floor (Figure 15).
  Rgb shape = at(img, *r.project(2, 0, 0));
  Rgb floor = at(img, *r.project(-5.3, -7.1, 0));
  EXPECT_GT(shape.r, floor.r + 0.15);
  EXPECT_NEAR(floor.r, 0.45, 0.12);
  EXPECT_NEAR(shape.r, 0.82, 0.12);
}

TEST_F(RenderTest, AttachedBlocksAreDarkAndTheDataLineColoursFaces) {
  auto sim = thesis(24);
  while (sim->worldPlugin().progress() < 6) sim->step();
  render::RenderOptions o;
  o.hud = false;
  o.parseOverlays("dataline");
  o.width = 800;
  o.height = 800;
  render::Renderer r(o);
  const render::Image& img = r.render(*sim);
  // Count green (attachable) and dark (attached) pixels around the structure.
  int green = 0, dark = 0;
  for (double x = -4; x <= 4; x += 0.05)
    for (double y = -4; y <= 4; y += 0.05) {
      auto p = r.project(x, y, 1.0);
      Rgb c = at(img, *p);
      if (c.g > 0.6 && c.r < 0.35 && c.b < 0.35) ++green;
      if (std::max({c.r, c.g, c.b}) < 0.3) ++dark;
    }
  EXPECT_GT(green, 20);
  EXPECT_GT(dark, 500);
}

// A plugin may draw with OSG itself through the optional VisualHook.
TEST_F(RenderTest, PluginsCanAddTheirOwnNodes) {
  plugin::Registry reg;
  auto dirs = plugin::Loader::defaultDirectories();
  dirs.push_back(std::string(VES_TEST_PLUGINS) + "/visual-hook");
  plugin::Loader(dirs).loadAll(reg);
  static open::DocumentReader reader(open::defaultSchemaFile());
  open::Scenario s = open::loadScenario(reader, std::string(VES_SOURCE_DIR) + "/xml/scenarios/thesis-testcase.xml",
                                        {"agents.count=2"});
  open::PluginUse marker;
  marker.element = "sensor";
  marker.label = "marker";
  marker.plugin = "test-marker";
  s.agents.sensors.push_back(marker);
  plugin::Simulation sim(s, reg);
  sim.step();
  render::RenderOptions o;
  render::Renderer r(o);
  const render::Image& img = r.render(sim);
  Rgb c = at(img, *r.project(0.5, 0.5, 1.5));
  EXPECT_GT(c.r, 0.9);
  EXPECT_LT(c.g, 0.1);
  EXPECT_GT(c.b, 0.9);
  // And without the plugin, the seed there is dark.
  plugin::Simulation plain(thesisScenario(), registry());
  plain.step();
  render::Renderer r2(o);
  const render::Image& img2 = r2.render(plain);
  Rgb d = at(img2, *r2.project(0.35, 0.35, 1.0));
  EXPECT_LT(d.r, 0.35);
}

TEST_F(RenderTest, OtherCamerasAndSizes) {
  auto sim = thesis(3);
  for (int i = 0; i < 10; ++i) sim->step();
  for (const char* cam : {"perspective", "follow:2"}) {
    render::RenderOptions o;
    o.camera = render::CameraSpec::parse(cam);
    o.width = 320;
    o.height = 200;
    render::Renderer r(o);
    const render::Image& img = r.render(*sim);
    ASSERT_EQ(img.rgba.size(), 320u * 200u * 4u);
    // Not one flat colour: something was drawn.
    int distinct = 0;
    const std::uint8_t* first = img.pixel(0, 0);
    for (int y = 0; y < 200; y += 5)
      for (int x = 0; x < 320; x += 5)
        if (std::abs(int(img.pixel(x, y)[0]) - int(first[0])) > 30) ++distinct;
    EXPECT_GT(distinct, 100) << cam;
  }
  if (true) {  // the followed agent is in the middle of its picture
    render::RenderOptions o;
    o.camera = render::CameraSpec::parse("follow:1");
    o.hud = false;
    render::Renderer r(o);
    const render::Image& img = r.render(*sim);
    const core::Vec2 a = sim->agents()[1].position(sim->world());
    auto p = r.project(a.x - 0.3, a.y - 0.45, 0.5);  // its south face, which the camera looks at
    ASSERT_TRUE(p);
    Rgb c = at(img, *p);
    EXPECT_GT(c.r, 0.35);
    EXPECT_GT(c.r, 2 * c.g);
  }
  EXPECT_THROW(render::CameraSpec::parse("side"), std::invalid_argument);
  render::RenderOptions bad;
  EXPECT_THROW(bad.parseOverlays("rays,smoke"), std::invalid_argument);
}
