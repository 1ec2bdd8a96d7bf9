// A body that moves in any direction and turns on the spot: the controller
// sets a body-frame velocity and a spin; limits cap them and Gaussian noise,
// if asked for, perturbs a command that moves (one to stand still stands).
#include <cmath>
#include <numbers>

#include "motion.h"
#include "ves/plugin/agent.h"
#include "ves/plugin/reading_noise.h"
#include "ves/plugin/register.h"

namespace ves::plugins::actuators {

class Holonomic final : public plugin::HolonomicActuator {
 public:
  explicit Holonomic(const plugin::Params& p)
      : maxSpeed_(p.real("max-speed")),
        maxSpin_(p.real("max-spin") * std::numbers::pi / 180),
        noise_(p.real("noise")),
        spinNoise_(p.real("spin-noise") * std::numbers::pi / 180) {}

  void bind(const plugin::BindContext& ctx) override {
    noise_.bind(ctx);
    spinNoise_.bind(ctx, "spin");
  }
  void setVelocity(core::Vec2 bodyFrame, double spin) override {
    velocity_ = bodyFrame;
    spin_ = spin;
    engaged_ = true;
  }
  void halt() override { velocity_ = {}, spin_ = 0, engaged_ = true; }

  void act(plugin::ActContext& ctx) override {
    // A drive never commanded leaves the body alone: an agent with another
    // drive (a wheeled robot in the construction world) is moved by that one.
    if (!engaged_) return;
    core::Vec2 v = velocity_;
    double spin = spin_;
    if (maxSpeed_ > 0 && v.length() > maxSpeed_) v = v * (maxSpeed_ / v.length());
    if (maxSpin_ > 0) spin = std::clamp(spin, -maxSpin_, maxSpin_);
    if (noise_.on() && (v.x != 0 || v.y != 0)) v += core::Vec2{noise_.draw(ctx.world), noise_.draw(ctx.world)};
    if (spin != 0) spin += spinNoise_.draw(ctx.world);
    // Into the world frame by the body's true heading; exact for one facing +x.
    const core::Footprint& b = ctx.world.entities()[ctx.agent.body()].box;
    if (b.cosYaw != 1 || b.sinYaw != 0) v = {v.x * b.cosYaw - v.y * b.sinYaw, v.x * b.sinYaw + v.y * b.cosYaw};
    motion_.apply(ctx, v, spin);
  }

  bool savesState() const override { return true; }
  void saveState(plugin::PluginState& s) const override {
    s.put("vx", velocity_.x);
    s.put("vy", velocity_.y);
    s.put("spin", spin_);
    motion_.saveState(s);
    s.put("engaged", engaged_);
    noise_.saveState(s);
    spinNoise_.saveState(s);
  }
  void loadState(const plugin::PluginState& s) override {
    velocity_ = {checkedCommand(s, "vx"), checkedCommand(s, "vy")};
    spin_ = checkedCommand(s, "spin");
    motion_.loadState(s);
    engaged_ = s.boolean("engaged");
    noise_.loadState(s);
    spinNoise_.loadState(s);
  }

 private:
  double maxSpeed_, maxSpin_;
  plugin::ReadingNoise noise_, spinNoise_;
  BodyMotion motion_;
  bool engaged_ = false;
  core::Vec2 velocity_;
  double spin_ = 0;
};

VES_PLUGIN(actuator, Holonomic, "holonomic",
           "Moves the body in any direction: velocity in the body frame (x ahead, y left) and spin, with limits and noise.",
           ves::param::real("max-speed", 0, "world units/s", "largest speed carried out (0: no limit)", 0.0),
           ves::param::real("max-spin", 0, "deg/s", "largest spin carried out (0: no limit)", 0.0),
           ves::param::real("noise", 0, "world units/s",
                            "standard deviation of Gaussian noise on each velocity component while moving (0: none)", 0.0),
           ves::param::real("spin-noise", 0, "deg/s", "standard deviation of Gaussian noise on the spin while turning (0: none)", 0.0))

}  // namespace ves::plugins::actuators
