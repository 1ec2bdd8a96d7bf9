// Two wheels a wheel base apart (ARGoS's differential-steering actuator): the
// controller sets the wheels' speeds; the body moves along its heading at
// their mean and turns at their difference over the base. Limits cap each
// wheel; Gaussian noise, if asked for, perturbs a wheel that turns.
#include <algorithm>

#include "motion.h"
#include "ves/plugin/agent.h"
#include "ves/plugin/reading_noise.h"
#include "ves/plugin/register.h"

namespace ves::plugins::actuators {

class DifferentialDrive final : public plugin::DifferentialDriveActuator {
 public:
  explicit DifferentialDrive(const plugin::Params& p)
      : wheelBase_(p.real("wheel-base")), maxSpeed_(p.real("max-speed")), noise_(p.real("noise")) {}

  void bind(const plugin::BindContext& ctx) override { noise_.bind(ctx); }
  void setWheelSpeeds(double left, double right) override { left_ = left, right_ = right, engaged_ = true; }
  void halt() override { left_ = right_ = 0, engaged_ = true; }
  std::pair<double, double> wheelSpeeds() const override { return {left_, right_}; }

  void act(plugin::ActContext& ctx) override {
    if (!engaged_) return;  // never commanded: the body is another drive's
    double left = left_, right = right_;
    if (maxSpeed_ > 0) left = std::clamp(left, -maxSpeed_, maxSpeed_), right = std::clamp(right, -maxSpeed_, maxSpeed_);
    if (left != 0) left += noise_.draw(ctx.world);
    if (right != 0) right += noise_.draw(ctx.world);
    const core::Footprint& b = ctx.world.entities()[ctx.agent.body()].box;
    motion_.apply(ctx, core::Vec2{b.cosYaw, b.sinYaw} * ((left + right) / 2), (right - left) / wheelBase_);
  }

  bool savesState() const override { return true; }
  void saveState(plugin::PluginState& s) const override {
    s.put("left", left_);
    s.put("right", right_);
    motion_.saveState(s);
    s.put("engaged", engaged_);
    noise_.saveState(s);
  }
  void loadState(const plugin::PluginState& s) override {
    left_ = checkedCommand(s, "left");
    right_ = checkedCommand(s, "right");
    motion_.loadState(s);
    engaged_ = s.boolean("engaged");
    noise_.loadState(s);
  }

 private:
  double wheelBase_, maxSpeed_;
  plugin::ReadingNoise noise_;
  BodyMotion motion_;
  bool engaged_ = false;
  double left_ = 0, right_ = 0;
};

VES_PLUGIN(actuator, DifferentialDrive, "differential-drive",
           "Two wheels a wheel base apart: wheel speeds in, motion along the heading and turning out (ARGoS's "
           "differential steering).",
           ves::param::real("wheel-base", 0.14, "world units", "distance between the wheels (the foot-bot's 14 cm)", 1e-6),
           ves::param::real("max-speed", 0, "world units/s", "largest wheel speed carried out (0: no limit)", 0.0),
           ves::param::real("noise", 0, "world units/s", "standard deviation of Gaussian noise on a turning wheel's speed (0: none)", 0.0))

}  // namespace ves::plugins::actuators
