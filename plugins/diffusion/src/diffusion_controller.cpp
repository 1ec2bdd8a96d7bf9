// argos3-examples' footbot_diffusion: average the proximity readings as
// vectors; if the average is short and points nearly straight ahead, drive
// both wheels at the cruise speed; otherwise turn away from the obstacle by
// stopping the wheel on its far side, through a differential drive.
#include <cmath>
#include <numbers>

#include "ves/plugin/agent.h"
#include "ves/plugin/plugin_state.h"
#include "ves/plugin/register.h"

namespace ves::plugins::diffusion {

class Diffusion final : public plugin::Controller {
 public:
  explicit Diffusion(const plugin::Params& p)
      : alpha_(p.real("alpha") * std::numbers::pi / 180), delta_(p.real("delta")), speed_(p.real("velocity")),
        label_(p.text("proximity-sensor")), wheelsLabel_(p.text("wheels")) {}

  void bind(plugin::ControlContext& ctx) override {
    proximity_ = &ctx.agent.requireSensor<plugin::ProximitySensor>(label_, "controller 'diffusion'");
    wheels_ = &ctx.agent.requireActuator<plugin::DifferentialDriveActuator>(wheelsLabel_, "controller 'diffusion'");
  }

  void control(plugin::ControlContext& ctx) override {
    const auto readings = proximity_->readings();
    const auto directions = proximity_->directions();
    core::Vec2 sum;
    for (std::size_t k = 0; k < readings.size(); ++k) sum += directions[k] * readings[k];
    const core::Vec2 mean = readings.empty() ? sum : sum * (1.0 / static_cast<double>(readings.size()));
    const double angle = std::atan2(mean.y, mean.x);
    double left = speed_, right = speed_;
    if (std::fabs(angle) > alpha_ || mean.length() >= delta_) {
      if (angle > 0) right = 0;  // obstacle on the left: turn right
      else left = 0;
    }
    wheels_->setWheelSpeeds(left, right);
    turning_ = left != right;
    ctx.agent.mode = turning_ ? "turn" : "straight";
  }

  std::vector<plugin::MetricSpec> metrics() const override {
    return {{"turning", "", "turning away from an obstacle this frame (share of robots)", plugin::MetricSpec::Scope::agent, true, true}};
  }
  double metric(std::size_t) const override { return turning_ ? 1 : 0; }

  bool savesState() const override { return true; }
  void saveState(plugin::PluginState& s) const override { s.put("turning", turning_); }
  void loadState(const plugin::PluginState& s) override { turning_ = s.boolean("turning"); }

 private:
  double alpha_, delta_, speed_;
  std::string label_, wheelsLabel_;
  const plugin::ProximitySensor* proximity_ = nullptr;
  plugin::DifferentialDriveActuator* wheels_ = nullptr;
  bool turning_ = false;
};

VES_PLUGIN(controller, Diffusion, "diffusion",
           "ARGoS foot-bot diffusion: straight on while the way ahead is clear, else turn away on one wheel.",
           ves::param::real("alpha", 7.5, "deg", "half-width of the go-straight cone", 0.0, 180.0),
           ves::param::real("delta", 0.1, "", "longest averaged proximity vector that still counts as clear", 0.0),
           ves::param::real("velocity", 0.05, "world units/s", "wheel speed (5 cm/s in metres)", 0.0),
           ves::param::text("proximity-sensor", "proximity", "label of the proximity ring"),
           ves::param::text("wheels", "wheels", "label of the differential drive"))

}  // namespace ves::plugins::diffusion
