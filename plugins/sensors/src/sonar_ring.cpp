// A simplified sonar: a ring of equally spaced horizontal rays from the agent's
// centre, first hit only, as a real sonar reports the nearest echo.
#include <cmath>
#include <numbers>

#include "ves/plugin/plugin_state.h"
#include "ves/plugin/reading_noise.h"
#include "ves/plugin/agent.h"
#include "ves/plugin/register.h"

namespace ves::plugins::sensors {

class SonarRing final : public plugin::RaySetSensor {
 public:
  explicit SonarRing(const plugin::Params& p)
      : range_(p.real("range")),
        height_(p.real("height")),
        ring_(static_cast<int>(p.integer("rays")), p.real("phase") * std::numbers::pi / 180),
        noise_(p.real("noise")) {
    for (int i = 0; i < ring_.size(); ++i) {
      plugin::RayReading r;
      r.direction = ring_.directions()[static_cast<std::size_t>(i)];
      r.range = range_;
      r.group = i;
      rays_.push_back(r);
    }
  }

  void bind(const plugin::BindContext& ctx) override { noise_.bind(ctx); }

  void sense(const plugin::SenseContext& ctx) override {
    const core::Vec2 o = ctx.agent.position(ctx.world);
    thread_local std::vector<core::RayHit> hits;  // scratch of this thread: agents' sensors stay small
    hits.resize(rays_.size());
    ctx.world.castRing(o, ring_, range_, height_, ctx.agent.body(), hits.data());
    for (std::size_t i = 0; i < rays_.size(); ++i) {
      rays_[i].origin = o;
      rays_[i].hit = hits[i];
      noise_.perturb(ctx.world, rays_[i]);
    }
  }

  std::span<const plugin::RayReading> rays() const override { return rays_; }
  // Readings are made anew each frame before anyone reads them; they are kept
  // all the same, so a restored world's first picture shows them.
  bool savesState() const override { return true; }
  void saveState(plugin::PluginState& s) const override {
    plugin::saveRays(s, rays_);
    noise_.saveState(s);
  }
  void loadState(const plugin::PluginState& s) override {
    plugin::loadRays(s, rays_);
    noise_.loadState(s);
  }

 private:
  double range_, height_;
  core::RayRing ring_;
  plugin::ReadingNoise noise_;
  std::vector<plugin::RayReading> rays_;
};

VES_PLUGIN(sensor, SonarRing, "sonar-ring", "Ring of horizontal rays around the agent; reports the first hit of each.",
           ves::param::integer("rays", 18, "number of rays, equally spaced", 1, 720),
           ves::param::real("range", 72.12, "ft", "length of each ray", 0.0),
           ves::param::real("phase", 0, "deg", "direction of the first ray (0 = east, counter-clockwise)"),
           ves::param::real("height", 0.5, "ft", "height of the rays above the floor", 0.0),
           ves::param::real("noise", 0, "ft", "standard deviation of Gaussian noise on each hit's distance (0: none)", 0.0))

}  // namespace ves::plugins::sensors
