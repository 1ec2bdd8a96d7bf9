// ARGoS's foot-bot light sensor (footbot_light_rotzonly): 24 readings in a
// ring turning with the body. Each light adds to the 13 sensors facing it:
// exp(-2 d) for d = distance to the light / its intensity (0 beyond 2.5),
// scaled down linearly with the sensor's angle from the light (0 at 90
// degrees); readings add up over lights and are kept within 0..1. A light is
// not seen when a body stands across the straight line from the robot's
// bottom point to it, as ARGoS checks: in a crowded nest the robots next to
// one shade its lights, which is what frees a robot that the light and a
// neighbour pull in opposite directions.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "site_of.h"
#include "ves/foraging/devices.h"
#include "ves/plugin/agent.h"
#include "ves/plugin/reading_noise.h"
#include "ves/plugin/plugin_state.h"
#include "ves/plugin/register.h"

namespace ves::plugins::foraging {
namespace {
constexpr double kPi = std::numbers::pi;
constexpr int kSensors = 24;
constexpr double kSpacing = kPi / 12, kHalfSpacing = kSpacing / 2;

double signedNormalize(double a) {
  a = std::fmod(a + kPi, 2 * kPi);
  if (a < 0) a += 2 * kPi;
  return a - kPi;
}

// Whether a body other than `self` stands across the line rising from the
// ground at `from` to a light `reach` away horizontally and `height` up: the
// line is at height t * height / reach where it enters a footprint t away, so
// a body blocks it when its top is at least that high. Only bodies within
// `tallest` of the ground can, so the search ends where the line passes
// above them all.
bool shaded(const core::World& w, core::Vec2 from, core::Vec2 to, double height, double tallest, core::EntityId self) {
  const core::Vec2 d = to - from;
  const double reach = d.length();
  if (reach <= 0 || height <= 0) return false;
  const core::Vec2 dir = d * (1 / reach);
  const double slope = height / reach, end = std::min(reach, tallest / slope);
  constexpr double kFloor = 1e-6;  // rays at the ground's height meet every standing body
  core::EntityId passed = self;
  double at = 0;
  // Each body passed over moves the search on; a handful at most lie within reach.
  for (int k = 0; k < 64 && at < end; ++k) {
    const core::RayHit h = w.cast(from + dir * at, dir, end - at, kFloor, self, passed);
    if (!h) return false;
    const double t = at + h.distance;
    if (w.entities()[h.entity].box.z1 >= t * slope) return true;
    passed = h.entity;
    at = t;
  }
  return false;
}
}  // namespace

class RingLightSensor final : public ves::foraging::LightSensor {
 public:
  explicit RingLightSensor(const plugin::Params& p) : noise_(p.real("noise")) {
    for (int k = 0; k < kSensors; ++k) angles_[static_cast<std::size_t>(k)] = signedNormalize(kHalfSpacing + kSpacing * k);
  }
  void bind(const plugin::BindContext& ctx) override {
    site_ = &siteOf(ctx);
    noise_.bind(ctx);
    // The foraging world's bodies keep their heights: the tallest bounds how far a light can be shaded.
    tallest_ = 0;
    for (const core::Entity& e : ctx.world.entities()) tallest_ = std::max(tallest_, e.box.z1);
  }
  void sense(const plugin::SenseContext& ctx) override {
    readings_.fill(0);
    const auto& b = ctx.world.entities()[ctx.agent.body()].box;
    for (const Light& l : site_->lights()) {
      if (l.intensity <= 0) continue;
      if (shaded(ctx.world, {b.x, b.y}, {l.x, l.y}, l.z, tallest_, ctx.agent.body())) continue;
      // From the robot's bottom point to the light, scaled by its intensity.
      const double dx = (l.x - b.x) / l.intensity, dy = (l.y - b.y) / l.intensity, dz = l.z / l.intensity;
      const double angle = std::atan2(dy, dx) - b.yaw;
      const double index = (angle - kHalfSpacing) / kSpacing;
      const int nearest = static_cast<int>(index > 0 ? index + 0.5 : index - 0.5);
      const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double value = d > 2.5 ? 0.0 : std::exp(-2 * d);
      for (int off = -6; off < 7; ++off) {
        const int k = ((nearest + off) % kSensors + kSensors) % kSensors;
        const double apart = std::fabs(signedNormalize(angle - angles_[static_cast<std::size_t>(k)]));
        readings_[static_cast<std::size_t>(k)] += value * (apart > kPi / 2 ? 0.0 : 1 - 2 * apart / kPi);
      }
    }
    for (double& r : readings_) r = std::clamp(r + noise_.draw(ctx.world), 0.0, 1.0);
  }
  std::span<const double> readings() const override { return readings_; }
  std::span<const double> angles() const override { return angles_; }
  bool savesState() const override { return true; }
  void saveState(plugin::PluginState& s) const override { noise_.saveState(s); }
  void loadState(const plugin::PluginState& s) override { noise_.loadState(s); }

 private:
  Site* site_ = nullptr;
  plugin::ReadingNoise noise_;
  double tallest_ = 0;
  std::array<double, kSensors> readings_{}, angles_{};
};

VES_PLUGIN(sensor, RingLightSensor, "light",
           "The foot-bot's light sensor (ARGoS footbot_light rot_z_only): 24 readings, 0 nothing to 1 saturated, "
           "exp(-2 d / intensity) from each light, spread over the sensors facing it.",
           ves::param::real("noise", 0, "", "standard deviation of Gaussian noise on each reading, kept within 0..1 (0: none)", 0.0, 1.0))

}  // namespace ves::plugins::foraging
