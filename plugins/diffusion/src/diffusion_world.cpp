// The world of ARGoS's diffusion experiments (argos3-examples, diffusion_*.argos):
// a walled square arena with static boxes and cylinders, and foot-bot-like
// robots, all placed uniformly at random with random headings and never
// overlapping. Units are metres. It has no goal: a run lasts its frame limit.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "ves/plugin/scatter.h"
#include "ves/plugin/start_spots.h"
#include "ves/open/document_error.h"
#include "ves/plugin/arena.h"
#include "ves/plugin/plugin_state.h"
#include "ves/plugin/register.h"

namespace ves::plugins::diffusion {
using core::EntityId;
using core::Vec2;

namespace {
const core::Colour kRobot{0.15f, 0.45f, 0.9f, 1};
const core::Colour kBox{0.6f, 0.42f, 0.25f, 1};
const core::Colour kCylinder{0.35f, 0.35f, 0.35f, 1};
const core::Colour kWall{0.55f, 0.55f, 0.6f, 0.35f};
}  // namespace

class DiffusionWorld final : public plugin::WorldPlugin {
 public:
  explicit DiffusionWorld(const plugin::Params& p)
      : width_(p.real("arena-width")), depth_(p.real("arena-depth")), wallHeight_(p.real("wall-height")),
        boxes_(static_cast<int>(p.integer("boxes"))), boxSize_(p.real("box-size")),
        cylinders_(static_cast<int>(p.integer("cylinders"))), cylinderRadius_(p.real("cylinder-radius")),
        obstacleHeight_(p.real("obstacle-height")), robotHeight_(p.real("robot-height")),
        friction_(p.real("friction")), trials_(static_cast<int>(p.integer("placement-trials"))),
        cellSize_(p.real("grid-cell")) {}

  // The foot-bot's: a positioning sensor and two wheels 14 cm apart.
  std::vector<open::PluginUse> equipment() const override {
    return {plugin::device("sensor", "position", "positioning"), plugin::device("actuator", "wheels", "differential-drive")};
  }

  core::WorldConfig configure(const open::Scenario& s, const plugin::Registry&) override {
    core::WorldConfig c = plugin::arenaConfig(arena(), cellSize_, s.world.origin);
    // ground, four walls, the obstacles, the robots
    c.bodies = 5 + static_cast<std::size_t>(boxes_) + static_cast<std::size_t>(cylinders_) +
               static_cast<std::size_t>(s.agentCount());
    return c;
  }

  std::vector<EntityId> build(plugin::BuildContext& ctx) override {
    core::World& w = ctx.world;
    const open::Scenario& s = ctx.scenario;
    walls_ = plugin::addArenaWalls(w, arena());
    const double hw = width_ / 2, hd = depth_ / 2;

    double robotRadius = 0;
    for (const open::AgentSettings& g : s.groups) robotRadius = std::max(robotRadius, g.size / 2);
    const double boxRadius = boxSize_ * std::numbers::sqrt2 / 2;  // placement keeps bounding circles apart
    plugin::Scatter scatter(-hw, -hd, hw, hd, std::max({robotRadius, boxRadius, cylinderRadius_}));
    auto spot = [&](core::Rng& rng, double radius, const char* what, int i) {
      Vec2 p;
      if (!scatter.place(rng, radius, trials_, p))
        throw open::DocumentError(s.world.origin.source, s.world.origin.line, s.world.origin.column,
                                  std::string("cannot place ") + what + " " + std::to_string(i) + " in " +
                                      std::to_string(trials_) + " trials: the arena is too crowded");
      return p;
    };
    core::Rng boxRng = w.seeds().stream("diffusion.boxes");
    for (int i = 0; i < boxes_; ++i) {
      const Vec2 p = spot(boxRng, boxRadius, "box", i);
      const double yaw = boxRng.uniform(0, 2 * std::numbers::pi);
      core::BoxEntity b;
      b.body = {p.x, p.y, obstacleHeight_ / 2, yaw, boxSize_ / 2, boxSize_ / 2, obstacleHeight_ / 2, 0, friction_, 0, 0, 0, false};
      b.colour = kBox;
      w.addBox(b);
    }
    core::Rng cylinderRng = w.seeds().stream("diffusion.cylinders");
    for (int i = 0; i < cylinders_; ++i) {
      const Vec2 p = spot(cylinderRng, cylinderRadius_, "cylinder", i);
      core::BoxEntity b;
      b.body = {p.x, p.y, obstacleHeight_ / 2, 0, cylinderRadius_, cylinderRadius_, obstacleHeight_ / 2, 0, friction_, 0, 0, 0, false, true};
      b.colour = kCylinder;
      w.addBox(b);
    }
    core::Rng robotRng = w.seeds().stream("diffusion.robots");
    const std::vector<plugin::StartSpot> spots = plugin::startSpots(s, scatter, robotRng, trials_);
    std::vector<EntityId> robots;
    robots.reserve(spots.size());
    for (const open::AgentSettings& g : s.groups)
      for (int j = 0; j < g.count; ++j) {
        const plugin::StartSpot& at = spots[robots.size()];
        const double radius = g.size / 2;
        core::BoxEntity b;
        // Round robots by default (the foot-bot); shape="box" for a square one.
        const bool round = g.shape != "box";
        b.body = {at.at.x, at.at.y, robotHeight_ / 2, at.yaw, radius, radius, robotHeight_ / 2, g.mass, friction_, 0, 0, 0, true, round};
        b.colour = kRobot;
        robots.push_back(w.addBox(b));
        starts_.push_back(at.at);
      }
    world_ = &w;
    robots_ = robots;
    return robots;
  }

  // How far the robots have spread: the diffusion experiment's measure.
  std::vector<plugin::MetricSpec> metrics() const override {
    return {{"mean_displacement", "m", "straight-line distance from where each robot started (mean over robots)",
             plugin::MetricSpec::Scope::agent, true}};
  }
  void measure(std::uint64_t, plugin::MetricValues& out) const override {
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      const auto& b = world_->entities()[robots_[i]].box;
      out.setAgent(0, i, (Vec2{b.x, b.y} - starts_[i]).length());
    }
  }

  // The world's bodies are the kernel's; it keeps where each robot started.
  bool savesState() const override { return true; }
  void saveState(plugin::PluginState& s) const override {
    for (std::size_t i = 0; i < starts_.size(); ++i) s.put("start" + std::to_string(i), starts_[i]);
  }
  void loadState(const plugin::PluginState& s) override {
    for (std::size_t i = 0; i < starts_.size(); ++i) starts_[i] = s.vec2("start" + std::to_string(i));
  }

  plugin::EntityRole roleOf(EntityId id) const override {
    return std::find(walls_.begin(), walls_.end(), id) != walls_.end() ? plugin::EntityRole::wall : plugin::EntityRole::plain;
  }

  // A light floor, so dark obstacles and blue robots stand out in pictures.
  void visuals(const plugin::VisualRequest&, plugin::Visuals& out) const override {
    out.quads.push_back({{0, 0}, {width_ / 2, depth_ / 2}, 0.001, {0.9f, 0.89f, 0.85f, 1}});
    out.unit = std::string("m");  // moved in: assigning the literal here trips a false -Wrestrict in GCC 12
    // Only what the picture holds.
    if (boxes_ > 0) out.legend.push_back({"box obstacle", kBox});
    if (cylinders_ > 0) out.legend.push_back({"cylinder obstacle", kCylinder});
  }

  bool hasGoal() const override { return false; }
  bool completed() const override { return false; }

 private:
  plugin::Arena arena() const { return {width_, depth_, wallHeight_, 0.1, friction_, kWall, "m"}; }
  double width_, depth_, wallHeight_;
  int boxes_;
  double boxSize_;
  int cylinders_;
  double cylinderRadius_, obstacleHeight_, robotHeight_, friction_;
  int trials_;
  double cellSize_;
  const core::World* world_ = nullptr;
  std::vector<EntityId> robots_;
  std::array<EntityId, 4> walls_{};
  std::vector<Vec2> starts_;  // by robot, where it was placed
};

VES_PLUGIN(world, DiffusionWorld, "diffusion",
           "ARGoS's foot-bot diffusion world, in metres: walled arena, static boxes and cylinders, robots placed at random.",
           ves::param::real("arena-width", 32, "m", "inner width of the arena (x)", 0.5, 4000.0),
           ves::param::real("arena-depth", 32, "m", "inner depth of the arena (y)", 0.5, 4000.0),
           ves::param::real("wall-height", 0.5, "m", "height of the walls", 0.01),
           ves::param::integer("boxes", 100, "static boxes placed at random", 0, 1000000),
           ves::param::real("box-size", 0.3, "m", "side of each box", 0.01),
           ves::param::integer("cylinders", 100, "static cylinders placed at random", 0, 1000000),
           ves::param::real("cylinder-radius", 0.15, "m", "radius of each cylinder", 0.01),
           ves::param::real("obstacle-height", 0.5, "m", "height of boxes and cylinders", 0.01),
           ves::param::real("robot-height", 0.146, "m", "height of a robot's body", 0.01),
           ves::param::real("friction", 0.5, "", "friction of every body", 0.0),
           ves::param::integer("placement-trials", 100, "random draws per object before placement fails (ARGoS max_trials)", 1, 100000),
           ves::param::real("grid-cell", 0.5, "m", "cell size of the ray grid", 0.05, 8.0))

}  // namespace ves::plugins::diffusion
