#include "ves/plugin/reading_noise.h"

#include <algorithm>

namespace ves::plugin {

void ReadingNoise::bind(const BindContext& ctx, std::string_view aspect) {
  // Sensors' streams keep the names they had before actuators had noise.
  purpose_ = (ctx.kind == Kind::actuator ? "noise.actuator." : "noise.") + std::string(ctx.label);
  if (!aspect.empty()) purpose_ += "." + std::string(aspect), key_ = std::string(aspect) + ".";
  agent_ = static_cast<std::uint64_t>(ctx.agent.index());
}

double ReadingNoise::drawNow(const core::World& world) {
  if (!rng_) rng_ = world.seeds().stream(purpose_, agent_);
  return sigma_ * rng_->normal();
}

void ReadingNoise::perturbNow(const core::World& world, RayReading& ray) {
  ray.hit.distance = std::clamp(ray.hit.distance + drawNow(world), 1e-9, ray.range);
  ray.hit.point = ray.origin + ray.direction * ray.hit.distance;
}

void ReadingNoise::saveState(PluginState& s) const {
  if (!on()) return;
  s.put(key_ + "noise-started", rng_.has_value());
  if (rng_) s.put(key_ + "noise-rng", *rng_);
}

void ReadingNoise::loadState(const PluginState& s) {
  if (!on()) return;
  rng_.reset();
  if (s.has(key_ + "noise-started") && s.boolean(key_ + "noise-started")) {
    rng_.emplace(0);
    s.rng(key_ + "noise-rng", *rng_);
  }
}

}  // namespace ves::plugin
