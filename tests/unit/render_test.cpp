// Renders known worlds off-screen (no DISPLAY) and checks what is drawn where:
// pixel colours at the projected positions of blocks, agents and the floor.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "scenario_worlds.h"
#include "ves/render/eye_view.h"
#include "ves/render/mode_palette.h"
#include "ves/render/renderer.h"

using namespace ves;

namespace {

const plugin::Registry& registry() { return tests::installedPlugins(); }

// The pictures' cases (an agent carrying by frame N, none yet at frame 30)
// were worked out under the plugins' own rules.
open::Scenario thesisScenario(int agents = 2) {
  return tests::scenario("thesis-testcase.xml", tests::withPluginRules({"agents.count=" + std::to_string(agents)}));
}

std::unique_ptr<plugin::Simulation> thesis(int agents) {
  return tests::world("thesis-testcase.xml", tests::withPluginRules({"agents.count=" + std::to_string(agents)}));
}

struct Rgb {
  double r, g, b;
};

// The same hue as `want` whatever the light: each channel over the brightest
// one agrees within 0.12.
bool looksLike(Rgb c, const core::Colour& want) {
  const double m = std::max({c.r, c.g, c.b}), n = std::max({double(want.r), double(want.g), double(want.b)});
  if (m < 0.05) return false;
  return std::abs(c.r / m - want.r / n) < 0.12 && std::abs(c.g / m - want.g / n) < 0.12 && std::abs(c.b / m - want.b / n) < 0.12;
}

Rgb at(const render::Image& img, core::Vec2 p) {
  const std::uint8_t* px = img.pixel(static_cast<int>(p.x), static_cast<int>(p.y));
  return {px[0] / 255.0, px[1] / 255.0, px[2] / 255.0};
}

// The top view at 800 x 800 without the HUD, at a sample count.
render::RenderOptions plainTopView(int msaa) {
  render::RenderOptions o;
  o.setMsaa(msaa);
  o.hud = false;
  o.setSize(800, 800);
  return o;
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
    // Behind the nose (the white arrowhead), on the agent's top.
    const core::Vec2 back = core::Vec2{f.x, f.y} - a.commandedVelocity().normalized() * 0.35;
    auto p = r.project(back.x, back.y, f.z1);
    if (!p) continue;
    EXPECT_TRUE(looksLike(at(img, *p), render::modeColour(a.mode))) << "agent " << a.index() << " in mode " << a.mode;
    ++agents;
  }
  const auto& store = w.entities();
  for (core::EntityId id = 0; id < store.size(); ++id) {
    const core::Entity& e = store[id];
    if (!(e.colour == core::Colour{1, 1, 1, 1}) || e.motion != core::Motion::Dynamic) continue;  // free blocks
    auto p = r.project(e.box.x + 0.25, e.box.y + 0.25, e.box.z1);  // off the box's edges
    if (!p) continue;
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
  EXPECT_GT(shape.r, floor.r + 0.12);
  EXPECT_NEAR(floor.r, 0.53, 0.1);
  EXPECT_NEAR(shape.r, 0.72, 0.1);
}

TEST_F(RenderTest, AttachedBlocksAreDarkAndTheDataLineColoursFaces) {
  auto sim = thesis(24);
  while (tests::metricNow(*sim, "blocks_placed") < 6) sim->step();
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
  s.groups[0].sensors.push_back(marker);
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
    auto p = r.project(a.x - 0.2, a.y - 0.5, 0.5);  // its south face, which the camera looks at
    ASSERT_TRUE(p);
    EXPECT_TRUE(looksLike(at(img, *p), render::modeColour(sim->agents()[1].mode))) << sim->agents()[1].mode;
  }
  EXPECT_THROW(render::CameraSpec::parse("side"), std::invalid_argument);
  render::RenderOptions bad;
  EXPECT_THROW(bad.parseOverlays("rays,smoke:3"), std::invalid_argument);
  // A bare name may be the world's own overlay; the world says whether it is.
  bad.parseOverlays("rays,smoke");
  try {
    bad.checkWorldOverlays(sim->worldPlugin(), "construction");
    ADD_FAILURE() << "the construction world does not draw smoke";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("one world 'construction' draws (dataline)"), std::string::npos) << e.what();
  }
  render::RenderOptions good;
  good.parseOverlays("dataline,ids");
  EXPECT_NO_THROW(good.checkWorldOverlays(sim->worldPlugin(), "construction"));
}

// From above, a carried block sits on its agent and both show: the block in
// the middle, the agent's mode colour around it.
TEST_F(RenderTest, ACarriedBlockAndItsAgentBothShowFromAbove) {
  auto sim = thesis(6);
  int carrier = -1;
  for (int i = 0; i < 20000 && carrier < 0; ++i) {
    sim->step();
    for (const plugin::Agent& a : sim->agents())
      if (tests::agentMetricNow(*sim, "holding", a.index()) == 1 && a.mode == "carry") carrier = a.index();
  }
  ASSERT_GE(carrier, 0);
  render::RenderOptions o;
  o.setSize(800, 800);
  render::Renderer r(o);
  const render::Image& img = r.render(*sim);
  const plugin::Agent& a = sim->agents()[static_cast<std::size_t>(carrier)];
  const core::Footprint& f = sim->world().entities()[a.body()].box;
  const core::Vec2 d = a.facing(sim->world()), side{-d.y, d.x};
  Rgb block = at(img, *r.project(f.x - d.x * 0.15, f.y - d.y * 0.15, 2));
  EXPECT_GT(std::min({block.r, block.g, block.b}), 0.7) << "the block on top";
  // Beside it (off the nose, which points along the velocity): the agent.
  const core::Vec2 v = a.commandedVelocity().normalized(), across{-v.y, v.x};
  const core::Vec2 rim = core::Vec2{f.x, f.y} + across * 0.42 - v * 0.2;
  EXPECT_TRUE(looksLike(at(img, *r.project(rim.x, rim.y, f.z1)), render::modeColour("carry")));
  (void)side;
}

// No wall between the perspective camera and the arena: the floor in the
// middle reads as floor (grey, not washed by a translucent pane).
TEST_F(RenderTest, NoWallPaneBetweenTheCameraAndTheFloor) {
  auto sim = thesis(2);
  for (const char* cam : {"perspective", "perspective:az=150,el=20", "perspective:az=-90,el=60,dist=40"}) {
    render::RenderOptions o;
    o.camera = render::CameraSpec::parse(cam);
    render::Renderer r(o);
    const render::Image& img = r.render(*sim);
    for (core::Vec2 q : {core::Vec2{6.2, -9.3}, core::Vec2{-10.1, 8.2}}) {
      auto p = r.project(q.x, q.y, 0);
      ASSERT_TRUE(p) << cam;
      Rgb c = at(img, *p);
      EXPECT_LT(std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b}), 0.08) << cam;  // grey
      EXPECT_GT(c.r, 0.25) << cam;
      EXPECT_LT(c.r, 0.7) << cam;
    }
  }
}

// The floor's grid lines show in a slanted view with every sample count: a
// pixel on a line is darker than the floor half a unit beside it. (With
// multisampling, lines on a polygon once lost its depth test and vanished.)
TEST_F(RenderTest, GridLinesShowAtASlantWithEverySampleCount) {
  auto sim = thesis(2);
  for (int msaa : {0, 4, 8}) {
    render::RenderOptions o;
    o.camera = render::CameraSpec::parse("perspective:az=35,el=35");
    o.setMsaa(msaa);
    o.hud = false;
    render::Renderer r(o);
    const render::Image& img = r.render(*sim);
    for (bool alongY : {false, true}) {
      int seen = 0, tried = 0;
      for (double a = -14.5; a <= 14.5; a += 3)    // lines at whole-and-a-half coordinates
        for (double b = -14; b <= 14; b += 1.7) {  // points along each
          auto line = alongY ? r.project(a, b, 0) : r.project(b, a, 0);
          auto beside = alongY ? r.project(a + 0.5, b, 0) : r.project(b, a + 0.5, 0);
          if (!line || !beside) continue;
          ++tried;
          double darkest = 1;  // a one-pixel line may fall beside the projected point
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) darkest = std::min(darkest, at(img, *line + core::Vec2{double(dx), double(dy)}).g);
          seen += darkest < at(img, *beside).g - 0.02;
        }
      ASSERT_GT(tried, 50);
      EXPECT_GT(seen, tried * 7 / 10) << "msaa " << msaa << (alongY ? ", lines along y: " : ", lines along x: ") << seen
                                      << " of " << tried;
    }
  }
}

// Shadows in the 3-D views: the floor just beyond each agent, away from the
// key light, is darker with shadows than without; the floor as far on the
// light's side is not.
TEST_F(RenderTest, AgentsCastShadowsAwayFromTheLight) {
  auto sim = thesis(12);
  for (int i = 0; i < 30; ++i) sim->step();
  auto renderer = [&](bool shadows) {
    render::RenderOptions o;
    o.camera = render::CameraSpec::parse("perspective:az=-120,el=70");
    o.shadows = shadows;
    o.hud = false;
    return std::make_unique<render::Renderer>(o);
  };
  auto a = renderer(true), b = renderer(false);
  const render::Image lit = a->render(*sim), flat = b->render(*sim);
  // Away from the light (-0.45, -0.7, 1): 0.9 ft along (0.45, 0.7) is 0.75 ft
  // from the centre, off a unit agent however it turns, and under its shadow.
  const core::Vec2 away{0.45 * 0.9, 0.7 * 0.9};
  auto bareFloor = [](Rgb c) { return c.g > 0.4 && std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b}) < 0.08; };
  int shaded = 0, tried = 0;
  for (const plugin::Agent& agent : sim->agents()) {
    const core::Vec2 c = agent.position(sim->world());
    auto behind = a->project(c.x + away.x, c.y + away.y, 0), before = a->project(c.x - away.x, c.y - away.y, 0);
    if (!behind || !before) continue;
    const Rgb off = at(flat, *behind);
    if (!bareFloor(off)) continue;  // an agent or block there, or the agent itself in front
    ++tried;
    shaded += at(lit, *behind).g < off.g - 0.08;
    const Rgb sunny = at(flat, *before);
    if (bareFloor(sunny)) {
      EXPECT_NEAR(at(lit, *before).g, sunny.g, 0.03) << "agent " << agent.index() << " lit side";
    }
  }
  ASSERT_GE(tried, 4);
  EXPECT_GE(shaded, tried - 1) << shaded << " of " << tried << " agents' shadows seen";
}

// Anti-aliasing: with 4 samples a pixel, silhouettes have in-between shades;
// without, hardly any. Round robots from above (a box's own edges are drawn
// as a shaded band in its faces, so they are smooth at any sample count).
TEST_F(RenderTest, EdgesAreAntiAliased) {
  auto sim = tests::world("diffusion-100.xml", {});
  for (int i = 0; i < 20; ++i) sim->step();
  auto mixed = [&](int msaa) {
    render::Renderer r(plainTopView(msaa));
    const render::Image& img = r.render(*sim);
    // Pixels on a ramp across a strong edge: well between both neighbours.
    int between = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 1; x + 1 < img.width; ++x) {
        const int l = img.pixel(x - 1, y)[1], m = img.pixel(x, y)[1], r = img.pixel(x + 1, y)[1];
        if (std::abs(l - r) > 40 && m > std::min(l, r) + 10 && m < std::max(l, r) - 10) ++between;
      }
    return between;
  };
  const int without = mixed(0), with = mixed(4), supersampled = mixed(8);
  EXPECT_GT(with, 2 * without + 50) << "without " << without << ", with " << with;
  EXPECT_GT(supersampled, 2 * without + 50) << "without " << without << ", with 8 " << supersampled;
}

// A block's edges show as a dark band just inside its faces, at every
// sample count: from above, a free (white) block is dark at its border and
// white in the middle.
TEST_F(RenderTest, BlockEdgesAreDrawnDark) {
  auto sim = thesis(1);
  for (int msaa : {0, 4, 8}) {
    render::Renderer r(plainTopView(msaa));
    const render::Image& img = r.render(*sim);
    const auto& store = sim->world().entities();
    int blocks = 0;
    for (core::EntityId id = 0; id < store.size(); ++id) {
      const core::Entity& e = store[id];
      if (!(e.colour == core::Colour{1, 1, 1, 1}) || e.motion != core::Motion::Dynamic) continue;  // free blocks
      auto mid = r.project(e.box.x, e.box.y, e.box.z1);
      auto rim = r.project(e.box.x + e.box.hx, e.box.y, e.box.z1);
      if (!mid || !rim) continue;
      // The last pixel whose centre is inside the top face, towards its
      // right border: within a pixel of it, so at least half in the band.
      rim->x = std::ceil(rim->x - 0.5) - 0.5;
      const Rgb m = at(img, *mid), b = at(img, *rim);
      EXPECT_GT(m.g, 0.75) << "msaa " << msaa << ": block " << id << " white in the middle";
      EXPECT_LT(b.g, m.g - 0.2) << "msaa " << msaa << ": block " << id << " dark at its border";
      ++blocks;
    }
    EXPECT_GE(blocks, 15) << "msaa " << msaa;
  }
}

// The legend lists every mode shown and the world's things; rays:N draws one agent's rays.
TEST_F(RenderTest, LegendAndOneAgentsRays) {
  auto sim = thesis(6);
  for (int i = 0; i < 60; ++i) sim->step();
  auto countIn = [](const render::Image& img, int x0, int y0, int x1, int y1, auto pred) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) n += pred(img.pixel(x, y));
    return n;
  };
  auto white = [](const std::uint8_t* p) { return p[0] > 225 && p[1] > 225 && p[2] > 225; };
  render::RenderOptions o;
  o.parseOverlays("legend");
  render::Renderer r(o);
  const render::Image& img = r.render(*sim);
  const int light = countIn(img, 480, 380, 640, 480, white);
  for (const plugin::Agent& a : sim->agents()) {  // a swatch of each mode shown
    const core::Colour c = render::modeColour(a.mode);
    const int swatch = countIn(img, 480, 300, 640, 480, [&](const std::uint8_t* p) {
      return std::abs(p[0] / 255.0 - c.r) < 0.04 && std::abs(p[1] / 255.0 - c.g) < 0.04 && std::abs(p[2] / 255.0 - c.b) < 0.04;
    });
    EXPECT_GT(swatch, 60) << a.mode;
  }
  render::RenderOptions plain;
  render::Renderer rp(plain);
  EXPECT_GT(light, countIn(rp.render(*sim), 480, 380, 640, 480, white) + 3000) << "a light legend panel at the top right";

  auto yellow = [](const std::uint8_t* p) { return p[0] > 200 && p[1] > 160 && p[2] < 60; };
  auto raysOf = [&](const char* overlay) {
    render::RenderOptions ro;
    ro.parseOverlays(overlay);
    render::Renderer rr(ro);
    return countIn(rr.render(*sim), 0, 0, 640, 480, yellow);
  };
  const int none = raysOf(""), one = raysOf("rays:2"), all = raysOf("rays");
  EXPECT_GT(one, none + 100);
  EXPECT_GT(all, 2 * one);
  render::RenderOptions bad;
  EXPECT_THROW(bad.parseOverlays("rays:x"), std::invalid_argument);
  EXPECT_THROW(bad.parseOverlays("trails:1"), std::invalid_argument);
  EXPECT_THROW(bad.setMsaa(3), std::invalid_argument);
  EXPECT_THROW(render::CameraSpec::parse("perspective:el=0"), std::invalid_argument);
  EXPECT_THROW(render::CameraSpec::parse("perspective:tilt=2"), std::invalid_argument);
  EXPECT_THROW(render::CameraSpec::parse("perspective:zoom=0"), std::invalid_argument);  // 0.05 to 50
  EXPECT_NO_THROW(render::CameraSpec::parse("perspective:az=10,el=20,zoom=2"));
}

TEST_F(RenderTest, TheEyeViewSeesWhatIsInFrontAndNothingBehind) {
  core::World w(core::WorldConfig{});
  core::BoxEntity eye, block, behind;
  eye.body = {0, 0, 0.5, 0, 0.5, 0.5, 0.5, 1, 0.5, 0, 0, 0, false};
  block.body = {4, 0.3, 0.5, 0, 0.5, 0.5, 0.5, 1, 0.5, 0, 0, 0, false};
  const core::EntityId self = w.addBox(eye), b = w.addBox(block);
  render::EyeView view(64, 48, 60, 100);
  const auto& east = view.render(w, {0, 0, 0.5, 0, 0}, self);
  // A 1 ft block 4 ft ahead fills about 2 * atan(0.5 / 3.5) / 60 deg of 64 pixels: ~9 columns.
  int pixels = 0;
  for (core::EntityId id : east) pixels += id == b;
  EXPECT_GT(pixels, 40);
  EXPECT_EQ(east[24 * 64 + 32 - 3], b) << "the middle row, a little left of the centre (looking east, +y is to the left)";
  EXPECT_EQ(east[24 * 64 + 2], core::kNoEntity) << "the left edge sees nothing";
  const auto& west = view.render(w, {0, 0, 0.5, M_PI, 0}, self);
  for (core::EntityId id : west) EXPECT_NE(id, b);
  // Another thing in between hides it.
  behind.body = {2, 0.3, 0.5, 0, 0.5, 1.5, 0.8, 1, 0.5, 0, 0, 0, false};
  const core::EntityId wall = w.addBox(behind);
  const auto& hidden = view.render(w, {0, 0, 0.5, 0, 0}, self);
  int still = 0, wallPixels = 0;
  for (core::EntityId id : hidden) still += id == b, wallPixels += id == wall;
  EXPECT_EQ(still, 0);
  EXPECT_GT(wallPixels, pixels);
}

// Every mode a scenario uses gets a colour of its own: the shipped controllers'
// modes (builders and diffusion robots may share a world) and a user's own, in
// the order they appear. Two near-identical pinks for "avoid" and "turn" were the bug.
TEST(ModePalette, EveryModeOfAScenarioGetsItsOwnColour) {
  render::ModePalette palette;
  const std::vector<std::string> modes = {"search", "fetch", "carry", "build", "wander", "escape", "straight", "turn",
                                          "avoid", "cruise", "shy", "rest", "dock", "flee", "home", "idle"};
  std::vector<core::Colour> colours;
  for (const std::string& m : modes) colours.push_back(palette.colour(m));
  for (std::size_t i = 0; i < modes.size(); ++i)
    for (std::size_t j = i + 1; j < modes.size(); ++j) {
      const double d = std::fabs(colours[i].r - colours[j].r) + std::fabs(colours[i].g - colours[j].g) +
                       std::fabs(colours[i].b - colours[j].b);
      EXPECT_GE(d, 0.3) << modes[i] << " and " << modes[j] << " look alike";
    }
  // Stable: a mode keeps its colour.
  const core::Colour again = palette.colour("avoid");
  EXPECT_EQ(again.r, colours[8].r);
  EXPECT_EQ(again.g, colours[8].g);
  // The shipped modes' colours are fixed, whatever came first.
  EXPECT_EQ(palette.colour("carry").g, render::modeColour("carry").g);
}

// A legend names only what the picture holds (issue: a researcher's second experiment).
namespace {
std::vector<std::string> legendOf(const plugin::Simulation& sim) {
  plugin::Visuals v;
  sim.worldPlugin().visuals(plugin::VisualRequest{}, v);
  std::vector<std::string> names;
  for (const plugin::VisualLegendEntry& e : v.legend) names.push_back(e.name);
  return names;
}
}  // namespace

TEST(WorldLegends, OnlyWhatThePictureHolds) {
  using V = std::vector<std::string>;
  EXPECT_EQ(legendOf(*tests::world("diffusion-100.xml", {})), (V{"box obstacle", "cylinder obstacle"}));
  EXPECT_EQ(legendOf(*tests::world("diffusion-100.xml", {"world.boxes=0"})), (V{"cylinder obstacle"}));
  EXPECT_EQ(legendOf(*tests::world("diffusion-100.xml", {"world.boxes=0", "world.cylinders=0"})), V{});
  EXPECT_EQ(legendOf(*tests::world("foraging.xml", {})), (V{"nest", "food item", "light"}));
  EXPECT_EQ(legendOf(*tests::world("foraging.xml", {"food.items=0"})), (V{"nest", "light"}));
  auto built = tests::world("thesis-testcase.xml", {});
  EXPECT_EQ(legendOf(*built), (V{"free block", "structure"}));
  while (!built->completed() && built->frame() < 20000) built->step();
  ASSERT_TRUE(built->completed());
  EXPECT_EQ(legendOf(*built), V{"structure"}) << "every block placed: no free block to name";
}
