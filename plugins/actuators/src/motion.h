#pragma once
// What both motion actuators do in the act phase: hand physics a world-frame
// velocity and spin for the agent's own body, and keep the command for
// checkpoints.
#include <string>

#include "ves/plugin/actuator.h"
#include "ves/plugin/plugin_state.h"

namespace ves::plugins::actuators {

class BodyMotion {
 public:
  // Spin is set only for bodies that have been asked to turn (and once more
  // to stop), so bodies that never turn are left to physics as they were.
  void apply(plugin::ActContext& ctx, core::Vec2 velocity, double spin);

  void saveState(plugin::PluginState& s) const { s.put("spinning", spinning_); }
  void loadState(const plugin::PluginState& s) { spinning_ = s.boolean("spinning"); }

 private:
  bool spinning_ = false;
};

// A command read back from a checkpoint: finite and of a size physics can take.
double checkedCommand(const plugin::PluginState& s, const std::string& key);

}  // namespace ves::plugins::actuators
