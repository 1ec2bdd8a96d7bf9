// ARGoS's foot-bot proximity sensor: rays in a ring fixed to the body (they
// turn with it), each reaching `reach` beyond the body's edge. A reading is 0
// when nothing is within reach; with response="linear" it grows linearly to 1
// at the body's edge, with response="argos" it follows ARGoS's curve for the
// distance d from the edge: 1 below 0.0099 m, else 0.0100527 / (d + 0.000163).
#include <algorithm>
#include <numbers>

#include "ves/plugin/agent.h"
#include "ves/plugin/reading_noise.h"
#include "ves/plugin/register.h"

namespace ves::plugins::diffusion {

class ProximityRing final : public plugin::ProximitySensor {
 public:
  explicit ProximityRing(const plugin::Params& p)
      : reach_(p.real("reach")),
        height_(p.real("height")),
        phase_(p.real("phase") * std::numbers::pi / 180),
        ring_(static_cast<int>(p.integer("rays")), phase_),
        noise_(p.real("noise")), argos_(p.text("response") == "argos") {
    const int n = ring_.size();
    for (int k = 0; k < n; ++k) {
      angles_.push_back(phase_ + 2 * std::numbers::pi * k / n);
      directions_.push_back(core::fromAngle(angles_.back()));
    }
    readings_.assign(static_cast<std::size_t>(n), 0);
    hits_.resize(static_cast<std::size_t>(n));
  }

  void bind(const plugin::BindContext& ctx) override { noise_.bind(ctx); }

  // Only the readings are kept up to date every frame (10,000 robots' sensor
  // state must stay small to stay in cache); rays() is worked out when asked.
  void sense(const plugin::SenseContext& ctx) override {
    const core::Footprint& me = ctx.world.entities()[ctx.agent.body()].box;
    origin_ = {me.x, me.y};
    radius_ = me.hx;
    ring_.setPhase(me.yaw + phase_);  // the ring turns with the body
    ctx.world.castRing(origin_, ring_, radius_ + reach_, height_, ctx.agent.body(), hits_.data());
    for (std::size_t k = 0; k < hits_.size(); ++k) {
      if (!hits_[k]) {
        readings_[k] = 0;
        continue;
      }
      const double d = std::max(0.0, hits_[k].distance - radius_);
      readings_[k] = argos_ ? (d < 0.0099 ? 1.0 : std::min(1.0, 0.0100527 / (d + 0.000163))) : std::clamp(1 - d / reach_, 0.0, 1.0);
    }
    // As ARGoS's noise_level: on every reading, then kept within 0..1.
    if (noise_.on())
      for (double& r : readings_) r = std::clamp(r + noise_.draw(ctx.world), 0.0, 1.0);
  }

  std::span<const plugin::RayReading> rays() const override {
    rays_.resize(hits_.size());
    for (std::size_t k = 0; k < hits_.size(); ++k)
      rays_[k] = {origin_, ring_.directions()[k], radius_ + reach_, hits_[k], static_cast<int>(k)};
    return rays_;
  }
  std::span<const double> readings() const override { return readings_; }
  std::span<const double> angles() const override { return angles_; }
  std::span<const core::Vec2> directions() const override { return directions_; }

  // Readings are sensed afresh at the start of every frame: only the noise
  // stream is kept between frames.
  bool savesState() const override { return true; }
  void saveState(plugin::PluginState& s) const override { noise_.saveState(s); }
  void loadState(const plugin::PluginState& s) override { noise_.loadState(s); }

 private:
  double reach_, height_, phase_;
  core::RayRing ring_;
  plugin::ReadingNoise noise_;
  bool argos_;
  core::Vec2 origin_;
  double radius_ = 0;
  std::vector<core::RayHit> hits_;
  std::vector<double> readings_, angles_;
  std::vector<core::Vec2> directions_;
  mutable std::vector<plugin::RayReading> rays_;
};

VES_PLUGIN(sensor, ProximityRing, "proximity-ring",
           "Ring of proximity rays turning with the body (ARGoS foot-bot): readings 0 (nothing in reach) to 1 (touching).",
           ves::param::integer("rays", 24, "number of rays, equally spaced", 1, 720),
           ves::param::real("reach", 0.1, "world units", "how far beyond the body's edge a ray reaches", 1e-6),
           ves::param::real("phase", 7.5, "deg", "angle of the first ray from straight ahead, counter-clockwise"),
           ves::param::real("height", 0.05, "world units", "height of the rays above the floor", 0.0),
           ves::param::real("noise", 0, "", "standard deviation of Gaussian noise on each reading, kept within 0..1 (0: none)", 0.0, 1.0),
           ves::param::text("response", "linear", "reading against distance: linear (1 touching to 0 at reach) or argos "
                            "(ARGoS's foot-bot curve)", {"linear", "argos"}))

}  // namespace ves::plugins::diffusion
