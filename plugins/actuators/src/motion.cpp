#include "motion.h"

#include <cmath>
#include <stdexcept>

#include "ves/plugin/agent.h"

namespace ves::plugins::actuators {

void BodyMotion::apply(plugin::ActContext& ctx, core::Vec2 velocity, double spin) {
  const core::EntityId body = ctx.agent.body();
  ctx.world.setVelocity(body, velocity);
  if (spin != 0 || spinning_) ctx.world.setSpin(body, spin);
  spinning_ = spin != 0;
  ctx.commandedVelocity = velocity;
}

double checkedCommand(const plugin::PluginState& s, const std::string& key) {
  const double v = s.real(key);
  if (!std::isfinite(v) || std::fabs(v) > 1e6) throw std::runtime_error("state value '" + key + "' is an impossible command");
  return v;
}

}  // namespace ves::plugins::actuators
