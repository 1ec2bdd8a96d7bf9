// A simplified sonar: a ring of equally spaced horizontal rays from the agent's
// centre, first hit only, as a real sonar reports the nearest echo.
#include <cmath>
#include <numbers>

#include "ves/plugin/agent.h"
#include "ves/plugin/register.h"

namespace ves::plugins::sensors {

class SonarRing final : public plugin::RaySetSensor {
 public:
  explicit SonarRing(const plugin::Params& p) : range_(p.real("range")), height_(p.real("height")) {
    const auto n = static_cast<int>(p.integer("rays"));
    const double phase = p.real("phase") * std::numbers::pi / 180;
    for (int i = 0; i < n; ++i) {
      plugin::RayReading r;
      r.direction = core::fromAngle(phase + 2 * std::numbers::pi * i / n);
      r.range = range_;
      r.group = i;
      rays_.push_back(r);
    }
  }

  void sense(const plugin::SenseContext& ctx) override {
    const core::EntityId self = ctx.agent.body();
    const core::Vec2 o = ctx.agent.position(ctx.world);
    for (plugin::RayReading& r : rays_) {
      r.origin = o;
      r.hit = ctx.world.cast(o, r.direction, range_, height_, self);
    }
  }

  std::span<const plugin::RayReading> rays() const override { return rays_; }

 private:
  double range_, height_;
  std::vector<plugin::RayReading> rays_;
};

VES_PLUGIN(sensor, SonarRing, "sonar-ring", "Ring of horizontal rays around the agent; reports the first hit of each.",
           ves::param::integer("rays", 18, "number of rays, equally spaced", 1, 720),
           ves::param::real("range", 72.12, "ft", "length of each ray", 0.0),
           ves::param::real("phase", 0, "deg", "direction of the first ray (0 = east, counter-clockwise)"),
           ves::param::real("height", 0.5, "ft", "height of the rays above the floor", 0.0))

}  // namespace ves::plugins::sensors
