// argos3-examples' footbot_foraging: rest in the nest, explore for food,
// return to the nest, with probabilities of switching that each robot's own
// experience (the food and collision rules) and what resting robots hear
// from others coming back (the social rule, over range-and-bearing) move up
// and down. Speeds are ARGoS's cm/s; the wheels take m/s.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "wheel_turning.h"
#include "ves/foraging/devices.h"
#include "ves/plugin/agent.h"
#include "ves/plugin/plugin_state.h"
#include "ves/plugin/register.h"

namespace ves::plugins::foraging {
namespace {
using core::Vec2;
constexpr double kPi = std::numbers::pi;
constexpr double kCmPerM = 100;

enum State : int { resting = 0, exploring = 1, returning = 2 };
enum Exploration : std::uint8_t { none = 0, successful = 1, unsuccessful = 2 };

double clamp01(double v) { return std::clamp(v, 0.0, 1.0); }
Vec2 polar(double length, double angle) { return {length * std::cos(angle), length * std::sin(angle)}; }
}  // namespace

class FootBotForaging final : public plugin::Controller {
 public:
  explicit FootBotForaging(const plugin::Params& p)
      : straightMin_(p.real("go-straight-min") * kPi / 180), straightMax_(p.real("go-straight-max") * kPi / 180),
        delta_(p.real("delta")),
        turning_(p.real("hard-turn-angle") * kPi / 180, p.real("soft-turn-angle") * kPi / 180, p.real("no-turn-angle") * kPi / 180,
                 p.real("max-speed")),
        maxSpeed_(p.real("max-speed")),
        initialRestToExplore_(p.real("rest-to-explore")), initialExploreToRest_(p.real("explore-to-rest")),
        foodExploreToRest_(p.real("food-explore-to-rest")), foodRestToExplore_(p.real("food-rest-to-explore")),
        collisionExploreToRest_(p.real("collision-explore-to-rest")), socialExploreToRest_(p.real("social-explore-to-rest")),
        socialRestToExplore_(p.real("social-rest-to-explore")), minimumResting_(p.integer("minimum-resting-time")),
        minimumUnsuccessful_(p.integer("minimum-unsuccessful-explore-time")), minimumSearch_(p.integer("minimum-search-for-place-in-nest-time")),
        foodRule_(p.boolean("food-rule")), collisionRule_(p.boolean("collision-rule")), socialRule_(p.boolean("social-rule")) {}

  void bind(plugin::ControlContext& ctx) override {
    const char* who = "controller 'foraging'";
    proximity_ = &ctx.agent.requireSensor<plugin::ProximitySensor>("proximity", who);
    light_ = &ctx.agent.requireSensor<ves::foraging::LightSensor>("light", who);
    ground_ = &ctx.agent.requireSensor<ves::foraging::GroundSensor>("ground", who);
    hearing_ = &ctx.agent.requireSensor<ves::foraging::RangeAndBearingSensor>("rab", who);
    item_ = &ctx.agent.requireSensor<plugin::BinarySensor>("item", who);
    wheels_ = &ctx.agent.requireActuator<plugin::DifferentialDriveActuator>("wheels", who);
    leds_ = &ctx.agent.requireActuator<ves::foraging::LedsActuator>("leds", who);
    speaking_ = &ctx.agent.requireActuator<ves::foraging::RangeAndBearingActuator>("rab", who);
    rng_ = ctx.seeds.stream("foraging", static_cast<std::uint64_t>(ctx.agent.index()));
    // As Reset(): resting, made to decide at once; red; nothing to tell.
    restToExplore_ = initialRestToExplore_, exploreToRest_ = initialExploreToRest_;
    timeRested_ = minimumResting_;
    leds_->setColour(kRed);
    speaking_->clearData();
    speaking_->setData(0, none);
    ctx.agent.mode = "resting";
  }

  void control(plugin::ControlContext& ctx) override {
    switch (state_) {
      case resting: rest(); break;
      case exploring: explore(); break;
      default: returnToNest(); break;
    }
    ctx.agent.mode = state_ == resting ? "resting" : state_ == exploring ? "exploring" : "returning";
  }

  std::vector<plugin::MetricSpec> metrics() const override {
    return {{"rest_to_explore", "", "chance a resting robot sets out, now (the rules move it)", plugin::MetricSpec::Scope::agent, true}};
  }
  double metric(std::size_t) const override { return restToExplore_; }

  bool savesState() const override { return true; }
  void saveState(plugin::PluginState& s) const override {
    s.put("state", static_cast<std::int64_t>(state_));
    s.put("turning", static_cast<std::int64_t>(turning_.mechanism()));
    s.put("last", static_cast<std::int64_t>(last_));
    s.put("rest-to-explore", restToExplore_);
    s.put("explore-to-rest", exploreToRest_);
    s.put("rested", timeRested_);
    s.put("unsuccessful", timeUnsuccessful_);
    s.put("searching", timeSearching_);
    s.put("rng", rng_);
  }
  void loadState(const plugin::PluginState& s) override {
    const std::int64_t st = s.integer("state"), tu = s.integer("turning"), la = s.integer("last");
    if (st < 0 || st > 2 || tu < 0 || tu > 2 || la < 0 || la > 2) throw std::runtime_error("a foraging state out of range");
    state_ = static_cast<State>(st), last_ = static_cast<Exploration>(la);
    turning_.setMechanism(static_cast<WheelTurning::Mechanism>(tu));
    restToExplore_ = s.real("rest-to-explore");
    exploreToRest_ = s.real("explore-to-rest");
    timeRested_ = s.integer("rested");
    timeUnsuccessful_ = s.integer("unsuccessful");
    timeSearching_ = s.integer("searching");
    s.rng("rng", rng_);
  }

 private:
  static constexpr core::Colour kRed{1, 0, 0, 1}, kGreen{0, 1, 0, 1}, kBlue{0, 0, 1, 1};

  // Both back ground sensors on grey: the robot is wholly in the nest.
  bool inNest() const {
    const auto& g = ground_->readings();
    return g[2] > 0.25 && g[2] < 0.75 && g[3] > 0.25 && g[3] < 0.75;
  }

  Vec2 vectorToLight() const {
    const auto r = light_->readings();
    const auto a = light_->angles();
    Vec2 sum;
    for (std::size_t i = 0; i < r.size(); ++i) sum += polar(r[i], a[i]);
    return sum.length() > 0 ? polar(1, std::atan2(sum.y, sum.x)) : Vec2{};
  }

  Vec2 diffusionVector(bool& collision) const {
    const auto r = proximity_->readings();
    const auto a = proximity_->angles();
    Vec2 sum;
    for (std::size_t i = 0; i < r.size(); ++i) sum += polar(r[i], a[i]);
    const double angle = std::atan2(sum.y, sum.x);
    if (angle >= straightMin_ && angle <= straightMax_ && sum.length() < delta_) {
      collision = false;
      return {1, 0};
    }
    collision = true;
    const double l = sum.length();
    return l > 0 ? Vec2{-sum.x / l, -sum.y / l} : Vec2{-1, 0};
  }

  void setWheelSpeedsFromVector(Vec2 heading) {
    const auto [left, right] = turning_.speeds(heading);
    wheels_->setWheelSpeeds(left / kCmPerM, right / kCmPerM);
  }

  void rest() {
    if (timeRested_ > minimumResting_ && rng_.uniform() < restToExplore_) {
      leds_->setColour(kGreen);
      state_ = exploring;
      timeRested_ = 0;
      return;
    }
    ++timeRested_;
    if (timeRested_ == 1) speaking_->setData(0, none);  // tell the last result once
    if (!socialRule_) return;
    for (const ves::foraging::Packet& p : hearing_->packets()) {
      if (p.data.empty()) continue;
      if (p.data[0] == successful) {
        restToExplore_ = clamp01(restToExplore_ + socialRestToExplore_);
        exploreToRest_ = clamp01(exploreToRest_ - socialExploreToRest_);
      } else if (p.data[0] == unsuccessful) {
        exploreToRest_ = clamp01(exploreToRest_ + socialExploreToRest_);
        restToExplore_ = clamp01(restToExplore_ - socialRestToExplore_);
      }
    }
  }

  void explore() {
    bool back = false;
    if (item_->active()) {
      if (foodRule_) {
        exploreToRest_ = clamp01(exploreToRest_ - foodExploreToRest_);
        restToExplore_ = clamp01(restToExplore_ + foodRestToExplore_);
      }
      last_ = successful;
      back = true;
    } else if (timeUnsuccessful_ > minimumUnsuccessful_) {
      if (rng_.uniform() < exploreToRest_) {
        last_ = unsuccessful;
        back = true;
      } else if (foodRule_) {
        exploreToRest_ = clamp01(exploreToRest_ + foodExploreToRest_);
        restToExplore_ = clamp01(restToExplore_ - foodRestToExplore_);
      }
    }
    if (back) {
      timeUnsuccessful_ = 0;
      timeSearching_ = 0;
      leds_->setColour(kBlue);
      state_ = returning;
      return;
    }
    ++timeUnsuccessful_;
    bool collision = false;
    const Vec2 diffusion = diffusionVector(collision);
    if (collision && collisionRule_) {
      exploreToRest_ = clamp01(exploreToRest_ + collisionExploreToRest_);
      restToExplore_ = clamp01(restToExplore_ - collisionExploreToRest_);
    }
    // In the nest, away from the light as well as from obstacles.
    if (inNest()) setWheelSpeedsFromVector(diffusion * maxSpeed_ - vectorToLight() * (maxSpeed_ * 0.25));
    else setWheelSpeedsFromVector(diffusion * maxSpeed_);
  }

  void returnToNest() {
    if (inNest()) {
      if (timeSearching_ > minimumSearch_) {
        wheels_->setWheelSpeeds(0, 0);
        speaking_->setData(0, last_);
        leds_->setColour(kRed);
        state_ = resting;
        timeSearching_ = 0;
        last_ = none;
        return;
      }
      ++timeSearching_;
    } else {
      timeSearching_ = 0;
    }
    bool collision = false;
    setWheelSpeedsFromVector(diffusionVector(collision) * maxSpeed_ + vectorToLight() * maxSpeed_);
  }

  double straightMin_, straightMax_, delta_;
  WheelTurning turning_;
  double maxSpeed_;
  double initialRestToExplore_, initialExploreToRest_, foodExploreToRest_, foodRestToExplore_, collisionExploreToRest_,
      socialExploreToRest_, socialRestToExplore_;
  std::int64_t minimumResting_, minimumUnsuccessful_, minimumSearch_;
  bool foodRule_, collisionRule_, socialRule_;

  const plugin::ProximitySensor* proximity_ = nullptr;
  const ves::foraging::LightSensor* light_ = nullptr;
  const ves::foraging::GroundSensor* ground_ = nullptr;
  const ves::foraging::RangeAndBearingSensor* hearing_ = nullptr;
  const plugin::BinarySensor* item_ = nullptr;
  plugin::DifferentialDriveActuator* wheels_ = nullptr;
  ves::foraging::LedsActuator* leds_ = nullptr;
  ves::foraging::RangeAndBearingActuator* speaking_ = nullptr;
  core::Rng rng_{0};

  State state_ = resting;
  Exploration last_ = none;
  double restToExplore_ = 0, exploreToRest_ = 0;
  std::int64_t timeRested_ = 0, timeUnsuccessful_ = 0, timeSearching_ = 0;
};

VES_PLUGIN(controller, FootBotForaging, "foraging",
           "ARGoS foot-bot foraging: rest in the nest, explore for food, return with it; the food, collision and social "
           "rules move each robot's chances of setting out and of giving up.",
           ves::param::real("go-straight-min", -5, "deg", "diffusion: least angle of the proximity vector still ahead"),
           ves::param::real("go-straight-max", 5, "deg", "diffusion: largest angle of the proximity vector still ahead"),
           ves::param::real("delta", 0.1, "", "diffusion: longest proximity vector that still counts as clear", 0.0),
           ves::param::real("hard-turn-angle", 90, "deg", "wheel turning: beyond it, turn on the spot", 0.0, 180.0),
           ves::param::real("soft-turn-angle", 70, "deg", "wheel turning: beyond it (from going straight), turn while driving", 0.0, 180.0),
           ves::param::real("no-turn-angle", 10, "deg", "wheel turning: within it, go straight", 0.0, 180.0),
           ves::param::real("max-speed", 10, "cm/s", "wheel turning: top wheel speed (ARGoS's cm/s)", 0.0, 1000.0),
           ves::param::real("rest-to-explore", 0.1, "", "initial chance a frame that a rested robot sets out", 0.0, 1.0),
           ves::param::real("explore-to-rest", 0.1, "", "initial chance a frame that an unlucky explorer gives up", 0.0, 1.0),
           ves::param::real("food-explore-to-rest", 0.01, "", "food rule: change of explore-to-rest", 0.0, 1.0),
           ves::param::real("food-rest-to-explore", 0.01, "", "food rule: change of rest-to-explore", 0.0, 1.0),
           ves::param::real("collision-explore-to-rest", 0.01, "", "collision rule: change on avoiding an obstacle", 0.0, 1.0),
           ves::param::real("social-explore-to-rest", 0.01, "", "social rule: change of explore-to-rest per message heard", 0.0, 1.0),
           ves::param::real("social-rest-to-explore", 0.01, "", "social rule: change of rest-to-explore per message heard", 0.0, 1.0),
           ves::param::integer("minimum-resting-time", 50, "frames a robot rests before it may set out", 0),
           ves::param::integer("minimum-unsuccessful-explore-time", 600, "frames an explorer searches before it may give up", 0),
           ves::param::integer("minimum-search-for-place-in-nest-time", 50, "frames a returning robot moves on in the nest before resting", 0),
           ves::param::boolean("food-rule", true, "apply the food rule"),
           ves::param::boolean("collision-rule", true, "apply the collision rule"),
           ves::param::boolean("social-rule", true, "apply the social rule (listen to robots coming back)"))

}  // namespace ves::plugins::foraging
