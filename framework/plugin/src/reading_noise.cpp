#include "ves/plugin/reading_noise.h"

#include <algorithm>

namespace ves::plugin {

void ReadingNoise::bind(const Agent& agent, const Sensor& self) {
  std::string label;
  for (const auto& [l, s] : agent.sensors())
    if (s.get() == &self) label = l;
  purpose_ = "noise." + label;
  agent_ = static_cast<std::uint64_t>(agent.index());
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
  s.put("noise-started", rng_.has_value());
  if (rng_) s.put("noise-rng", *rng_);
}

void ReadingNoise::loadState(const PluginState& s) {
  if (!on()) return;
  rng_.reset();
  if (s.has("noise-started") && s.boolean("noise-started")) {
    rng_.emplace(0);
    s.rng("noise-rng", *rng_);
  }
}

}  // namespace ves::plugin
