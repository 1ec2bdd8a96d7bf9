// ARGoS's foot-bot motor-ground sensor (footbot_motor_ground_rotzonly): the
// floor's grey level under four points near the wheels, turning with the body.
#include <algorithm>

#include "site_of.h"
#include "ves/foraging/devices.h"
#include "ves/plugin/agent.h"
#include "ves/plugin/reading_noise.h"
#include "ves/plugin/plugin_state.h"
#include "ves/plugin/register.h"

namespace ves::plugins::foraging {

class MotorGroundSensor final : public ves::foraging::GroundSensor {
 public:
  // The foot-bot's four, body frame: front left, back left, back right, front right.
  static constexpr std::array<core::Vec2, 4> kOffsets{{{0.063, 0.0116}, {-0.063, 0.0116}, {-0.063, -0.0116}, {0.063, -0.0116}}};

  explicit MotorGroundSensor(const plugin::Params& p) : noise_(p.real("noise")) {}
  void bind(const plugin::BindContext& ctx) override {
    site_ = &siteOf(ctx);
    noise_.bind(ctx);
  }
  void sense(const plugin::SenseContext& ctx) override {
    const auto& b = ctx.world.entities()[ctx.agent.body()].box;
    for (std::size_t i = 0; i < 4; ++i) {
      const core::Vec2 o = kOffsets[i];
      const core::Vec2 at{b.x + o.x * b.cosYaw - o.y * b.sinYaw, b.y + o.x * b.sinYaw + o.y * b.cosYaw};
      readings_[i] = std::clamp(site_->floorGrey(at) + noise_.draw(ctx.world), 0.0, 1.0);
    }
  }
  const std::array<double, 4>& readings() const override { return readings_; }
  bool savesState() const override { return true; }
  void saveState(plugin::PluginState& s) const override { noise_.saveState(s); }
  void loadState(const plugin::PluginState& s) override { noise_.loadState(s); }

 private:
  Site* site_ = nullptr;
  plugin::ReadingNoise noise_;
  std::array<double, 4> readings_{};
};

VES_PLUGIN(sensor, MotorGroundSensor, "motor-ground",
           "The foot-bot's motor-ground sensor (ARGoS footbot_motor_ground rot_z_only): the floor's grey under four points "
           "(1 white, 0.5 grey, 0 black).",
           ves::param::real("noise", 0, "", "standard deviation of Gaussian noise on each reading, kept within 0..1 (0: none)", 0.0, 1.0))

}  // namespace ves::plugins::foraging
