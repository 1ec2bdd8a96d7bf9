// Ray proximity: the distance to the first thing along one fixed ray, like a
// single range finder. Agents do not rotate, so the angle is in world axes.
#include <numbers>

#include "ves/plugin/plugin_state.h"
#include "ves/plugin/reading_noise.h"
#include "ves/plugin/agent.h"
#include "ves/plugin/register.h"

namespace ves::plugins::sensors {

class RayProximity final : public plugin::RaySetSensor {
 public:
  explicit RayProximity(const plugin::Params& p) : height_(p.real("height")), noise_(p.real("noise")) {
    ray_.direction = core::fromAngle(p.real("angle") * std::numbers::pi / 180);
    ray_.range = p.real("range");
  }

  void bind(const plugin::BindContext& ctx) override { noise_.bind(ctx); }

  void sense(const plugin::SenseContext& ctx) override {
    ray_.origin = ctx.agent.position(ctx.world);
    ray_.hit = ctx.world.cast(ray_.origin, ray_.direction, ray_.range, height_, ctx.agent.body());
    noise_.perturb(ctx.world, ray_);
  }

  std::span<const plugin::RayReading> rays() const override { return {&ray_, 1}; }
  bool savesState() const override { return true; }
  void saveState(plugin::PluginState& s) const override {
    plugin::saveRays(s, {&ray_, 1});
    noise_.saveState(s);
  }
  void loadState(const plugin::PluginState& s) override {
    plugin::loadRays(s, {&ray_, 1});
    noise_.loadState(s);
  }

 private:
  double height_;
  plugin::ReadingNoise noise_;
  plugin::RayReading ray_;
};

VES_PLUGIN(sensor, RayProximity, "ray-proximity", "One ray from the agent's centre; distance to the first hit.",
           ves::param::real("angle", 0, "deg", "direction of the ray (0 = east, counter-clockwise)"),
           ves::param::real("range", 10, "ft", "length of the ray", 0.0),
           ves::param::real("height", 0.5, "ft", "height of the ray above the floor", 0.0),
           ves::param::real("noise", 0, "ft", "standard deviation of Gaussian noise on the hit's distance (0: none)", 0.0))

}  // namespace ves::plugins::sensors
