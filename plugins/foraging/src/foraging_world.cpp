// The world of ARGoS's foraging example (argos3-examples: foraging.argos and
// its loop functions): a walled arena with a grey nest, food items as black
// discs on the floor (not bodies), lights, and foot-bots. Its rules are the
// loop functions': a robot without food that stands on an item outside the
// nest picks it up; one with food that reaches the nest drops it, and a new
// item appears at random; every item is worth energy, every walking robot
// costs some each tick. Units are metres. It has no goal: a run lasts its
// frame limit.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>

#include "food_field.h"
#include "site.h"
#include "world_parts.h"
#include "ves/open/document_error.h"
#include "ves/plugin/agent.h"
#include "ves/plugin/arena.h"
#include "ves/plugin/plugin_state.h"
#include "ves/plugin/register.h"
#include "ves/plugin/scatter.h"
#include "ves/plugin/start_spots.h"

namespace ves::plugins::foraging {
using core::EntityId;
using core::Vec2;

namespace {
const core::Colour kRobot{0.35f, 0.35f, 0.38f, 1};
const core::Colour kWall{0.55f, 0.55f, 0.6f, 0.35f};
const core::Colour kFood{0.05f, 0.05f, 0.05f, 1};
}  // namespace

class ForagingWorld final : public plugin::WorldPlugin, public Site {
 public:
  explicit ForagingWorld(const plugin::Params& p)
      : width_(p.real("arena-width")), depth_(p.real("arena-depth")), wallHeight_(p.real("wall-height")),
        wallThickness_(p.real("wall-thickness")), robotHeight_(p.real("robot-height")), friction_(p.real("friction")), wallFriction_(p.real("wall-friction")),
        trials_(static_cast<int>(p.integer("placement-trials"))), cellSize_(p.real("grid-cell")) {}

  std::vector<std::string> partNames() const override { return {"nest", "food", "light"}; }

  // The foot-bot's devices, as foraging.argos lists them.
  std::vector<open::PluginUse> equipment() const override {
    using plugin::device;
    return {device("sensor", "position", "positioning"),
            device("sensor", "proximity", "proximity-ring", {{"response", "argos"}, {"height", "0.06"}}),
            device("sensor", "light", "light"),
            device("sensor", "ground", "motor-ground"),
            device("sensor", "rab", "range-and-bearing"),
            device("sensor", "item", "food-item"),
            device("actuator", "wheels", "differential-drive"),
            device("actuator", "leds", "leds"),
            device("actuator", "rab", "range-and-bearing")};
  }

  core::WorldConfig configure(const open::Scenario& s, const plugin::Registry&) override {
    parts_ = readParts(s, {-width_ / 2, -depth_ / 2, width_ / 2, depth_ / 2});
    core::WorldConfig c = plugin::arenaConfig(arena(), cellSize_, s.world.origin);
    c.bodies = 5 + static_cast<std::size_t>(s.agentCount());  // ground, four walls, the robots
    return c;
  }

  std::vector<EntityId> build(plugin::BuildContext& ctx) override {
    core::World& w = ctx.world;
    const open::Scenario& s = ctx.scenario;
    walls_ = plugin::addArenaWalls(w, arena());
    double robotRadius = 0;
    for (const open::AgentSettings& g : s.groups) robotRadius = std::max(robotRadius, g.size / 2);
    plugin::Scatter scatter(-width_ / 2, -depth_ / 2, width_ / 2, depth_ / 2, robotRadius);
    core::Rng robotRng = w.seeds().stream("foraging.robots");
    // As <distribute>: uniform in the group's region (default: the nest), uniform heading.
    const Region& nest = parts_.nest;
    const std::vector<plugin::StartSpot> spots =
        plugin::startSpots(s, scatter, robotRng, trials_, plugin::StartRegion{nest.x0, nest.y0, nest.x1, nest.y1, "the nest"});
    for (const open::AgentSettings& g : s.groups)
      for (int j = 0; j < g.count; ++j) {
        const plugin::StartSpot& at = spots[robots_.size()];
        const double radius = g.size / 2;
        core::BoxEntity b;
        b.body = {at.at.x, at.at.y, robotHeight_ / 2, at.yaw, radius, radius, robotHeight_ / 2, g.mass, friction_, 0, 0, 0, true, true};
        b.colour = kRobot;
        robots_.push_back(w.addBox(b));
      }
    const std::size_t n = robots_.size();
    carrying_.assign(n, -1);
    delivered_.assign(n, 0);
    leds_.assign(n, core::Colour{1, 0, 0, 1});  // ARGoS's controller starts them red
    medium_.resize(n);
    rng_.emplace(w.seeds().stream("foraging.food"));
    food_.emplace(parts_.food.radius, width_, depth_);
    for (int i = 0; i < parts_.food.items; ++i) food_->add(drawFoodSpot());
    world_ = &w;
    w.addSystem(core::WritePhase::post, "foraging.loop", [this](core::World&) { loopStep(); });
    return robots_;
  }

  void bindAgents(std::span<plugin::Agent> agents) override {
    for (plugin::Agent& a : agents) wheels_.push_back(a.actuator<plugin::DifferentialDriveActuator>("wheels"));
  }

  // Site, for the devices.
  double floorGrey(Vec2 p) const override {
    if (parts_.nest.contains(p)) return parts_.nestGrey;
    return food_->itemAt(p) >= 0 ? 0.0 : 1.0;
  }
  std::span<const Light> lights() const override { return parts_.lights; }
  bool carrying(int robot) const override { return carrying_[static_cast<std::size_t>(robot)] >= 0; }
  void setLed(int robot, core::Colour c) override { leds_[static_cast<std::size_t>(robot)] = c; }
  void send(int robot, std::span<const std::uint8_t> data) override { medium_.send(static_cast<std::size_t>(robot), data); }
  const MessageMedium& medium() const override { return medium_; }
  std::span<const EntityId> robotBodies() const override { return robots_; }

  // The loop functions' step, in robot order, after physics: drop food in
  // the nest (a new item appears), pick an item up outside it, count
  // walkers (robots whose wheels are turning; ARGoS asks the controller
  // whether it rests, and its resting robots stand with their wheels
  // stopped); then the messages sent this frame reach the medium.
  void loopStep() {
    walking_ = 0;
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      const auto& b = world_->entities()[robots_[i]].box;
      const Vec2 p{b.x, b.y};
      if (plugin::DifferentialDriveActuator* w = i < wheels_.size() ? wheels_[i] : nullptr) {
        const auto [left, right] = w->wheelSpeeds();
        if (left != 0 || right != 0) ++walking_;
      }
      if (carrying_[i] >= 0) {
        if (!parts_.nest.contains(p)) continue;
        food_->move(carrying_[i], drawFoodSpot());
        carrying_[i] = -1;
        ++delivered_[i];
        ++collected_;
        energy_ = addEnergy(energy_, parts_.food.energyPerItem);
      } else if (!parts_.nest.contains(p)) {
        const int item = food_->itemAt(p);
        if (item < 0) continue;
        food_->hide(item);
        carrying_[i] = item;
      }
    }
    energy_ = addEnergy(energy_, -static_cast<std::int64_t>(walking_) * parts_.food.energyPerWalkingRobot);
    medium_.deliver(*world_, robots_);
  }

  std::vector<plugin::MetricSpec> metrics() const override {
    using S = plugin::MetricSpec::Scope;
    return {{"food_collected", "items", "food items brought to the nest", S::run},
            {"energy", "", "the loop functions' energy: +energy-per-item an item, -energy-per-walking-robot a walking robot a frame", S::run},
            {"walking", "robots", "robots whose wheels turn (exploring or returning)", S::run},
            {"resting", "robots", "robots standing still (resting in the nest)", S::run},
            {"items_delivered", "items", "food items this robot brought to the nest", S::agent},
            {"carrying", "", "carries a food item now (share of robots)", S::agent, true, true}};
  }
  void measure(std::uint64_t, plugin::MetricValues& out) const override {
    out.set(0, static_cast<double>(collected_));
    out.set(1, static_cast<double>(energy_));
    out.set(2, static_cast<double>(walking_));
    out.set(3, static_cast<double>(robots_.size() - walking_));
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      out.setAgent(4, i, static_cast<double>(delivered_[i]));
      out.setAgent(5, i, carrying_[i] >= 0 ? 1 : 0);
    }
  }
  std::string progressText() const override {
    return std::to_string(collected_) + " food items collected, energy " + std::to_string(energy_);
  }
  std::string progressBrief() const override { return "food " + std::to_string(collected_); }

  plugin::EntityRole roleOf(EntityId id) const override {
    return std::find(walls_.begin(), walls_.end(), id) != walls_.end() ? plugin::EntityRole::wall : plugin::EntityRole::plain;
  }
  void visuals(const plugin::VisualRequest&, plugin::Visuals& out) const override;

  bool hasGoal() const override { return false; }
  bool completed() const override { return false; }

  bool savesState() const override { return true; }
  void saveState(plugin::PluginState& s) const override {
    food_->saveState(s);
    s.put("rng", *rng_);
    s.put("collected", static_cast<std::int64_t>(collected_));
    s.put("energy", energy_);
    s.put("walking", static_cast<std::int64_t>(walking_));
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      const std::string k = std::to_string(i);
      s.put("carrying" + k, static_cast<std::int64_t>(carrying_[i]));
      s.put("delivered" + k, static_cast<std::int64_t>(delivered_[i]));
      s.put("led-red" + k, static_cast<double>(leds_[i].r));
      s.put("led-green" + k, static_cast<double>(leds_[i].g));
      s.put("led-blue" + k, static_cast<double>(leds_[i].b));
      std::string bytes;
      for (std::uint8_t v : medium_.heard(i)) bytes += std::to_string(v) + " ";
      s.put("heard" + k, bytes);
    }
  }
  void loadState(const plugin::PluginState& s) override;

 private:
  plugin::Arena arena() const { return {width_, depth_, wallHeight_, wallThickness_, wallFriction_, kWall, "m"}; }
  Vec2 drawFoodSpot() {
    const Region& r = parts_.food.region;
    const double x = rng_->uniform(r.x0, r.x1);
    return {x, rng_->uniform(r.y0, r.y1)};
  }

  double width_, depth_, wallHeight_, wallThickness_, robotHeight_, friction_, wallFriction_;
  int trials_;
  double cellSize_;
  WorldParts parts_;
  const core::World* world_ = nullptr;
  std::array<EntityId, 4> walls_{};
  std::vector<EntityId> robots_;
  std::vector<plugin::DifferentialDriveActuator*> wheels_;
  std::optional<core::Rng> rng_;
  std::optional<FoodField> food_;
  std::vector<int> carrying_;            // by robot: the item it carries, -1 for none
  std::vector<std::int64_t> delivered_;  // by robot
  std::vector<core::Colour> leds_;
  MessageMedium medium_;
  std::int64_t collected_ = 0, energy_ = 0;
  std::size_t walking_ = 0;
};

void ForagingWorld::loadState(const plugin::PluginState& s) {
  food_->loadState(s);
  s.rng("rng", *rng_);
  collected_ = s.integer("collected");
  energy_ = s.integer("energy");
  walking_ = static_cast<std::size_t>(s.integer("walking"));
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    const std::string k = std::to_string(i);
    carrying_[i] = static_cast<int>(s.integer("carrying" + k));
    if (carrying_[i] < -1 || carrying_[i] >= food_->size()) throw std::runtime_error("robot " + k + " carries an item that does not exist");
    delivered_[i] = s.integer("delivered" + k);
    leds_[i] = {static_cast<float>(s.real("led-red" + k)), static_cast<float>(s.real("led-green" + k)),
                static_cast<float>(s.real("led-blue" + k)), 1};
    std::vector<std::uint8_t> heard;
    std::istringstream bytes(s.text("heard" + k));
    for (int v; bytes >> v;) heard.push_back(static_cast<std::uint8_t>(v));
    medium_.setHeard(i, std::move(heard));
  }
  medium_.place(*world_, robots_);
}

// A light floor, the nest grey, the food as black discs, the lights as
// yellow squares at the wall, each robot's LEDs as a dot of their colour.
void ForagingWorld::visuals(const plugin::VisualRequest&, plugin::Visuals& out) const {
  out.quads.push_back({{0, 0}, {width_ / 2, depth_ / 2}, 0.001, {0.96f, 0.96f, 0.94f, 1}});
  const Region& n = parts_.nest;
  const float g = static_cast<float>(parts_.nestGrey);
  out.quads.push_back({{(n.x0 + n.x1) / 2, (n.y0 + n.y1) / 2}, {(n.x1 - n.x0) / 2, (n.y1 - n.y0) / 2}, 0.002, {g, g, g, 1}});
  const double r = parts_.food.radius;
  bool anyFood = false;
  food_->forEachShown([&](Vec2 c) {
    anyFood = true;
    // A disc as horizontal strips.
    constexpr int kStrips = 7;
    for (int k = 0; k < kStrips; ++k) {
      const double y = -r + (2 * k + 1) * r / kStrips;
      out.quads.push_back({{c.x, c.y + y}, {std::sqrt(std::max(0.0, r * r - y * y)), r / kStrips}, 0.003, kFood});
    }
  });
  for (const Light& l : parts_.lights) out.quads.push_back({{l.x, l.y}, {0.06, 0.06}, wallHeight_ + 0.01, l.colour});
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    const core::Colour& led = leds_[i];
    if (led.r == 0 && led.g == 0 && led.b == 0) continue;  // off: nothing lit (black would read as a food item)
    const auto& b = world_->entities()[robots_[i]].box;
    out.quads.push_back({{b.x, b.y}, {b.hx * 0.45, b.hx * 0.45}, robotHeight_ + 0.01, led});
  }
  out.unit = "m";
  // Only what the picture holds.
  out.legend = {{"nest", {g, g, g, 1}}};
  if (anyFood) out.legend.push_back({"food item", kFood});
  if (!parts_.lights.empty()) out.legend.push_back({"light", parts_.lights[0].colour});
}

VES_PLUGIN(world, ForagingWorld, "foraging",
           "ARGoS's foot-bot foraging world, in metres: walled arena, a grey nest, food items on the floor, lights; "
           "the loop functions' pick-up, drop, new items and energy.",
           ves::param::real("arena-width", 3.9, "m", "inner width of the arena (x); foraging.argos: 4 m between the walls' centres", 0.5, 4000.0),
           ves::param::real("arena-depth", 3.9, "m", "inner depth of the arena (y)", 0.5, 4000.0),
           ves::param::real("wall-height", 0.5, "m", "height of the walls", 0.01),
           ves::param::real("wall-thickness", 0.1, "m", "thickness of the walls", 0.01, 10.0),
           ves::param::real("robot-height", 0.146899733, "m", "height of a foot-bot's body", 0.01),
           ves::param::real("friction", 0.7, "", "friction of a robot's body (two bodies touching: the product, as in ARGoS's dynamics2d, "
                            "whose foot-bots have 0.7)", 0.0),
           ves::param::real("wall-friction", 0.1, "", "friction of the walls (ARGoS's dynamics2d gives fixed boxes 0.1, so a robot "
                            "slides along them)", 0.0),
           ves::param::integer("placement-trials", 100, "random draws per robot before placement fails (ARGoS max_trials)", 1, 100000),
           ves::param::real("grid-cell", 0.25, "m", "cell size of the ray grid", 0.05, 8.0))

}  // namespace ves::plugins::foraging
