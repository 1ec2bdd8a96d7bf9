#pragma once
#include "ves/plugin/agent.h"
#include "ves/plugin/plugin.h"
#include "ves/plugin/world_plugin.h"

namespace ves::plugin {

struct ControlContext {
  const core::World& world;  // read-only: only the act and physics phases change the world
  Agent& agent;
  WorldPlugin& worldPlugin;
};

// Runs in the control phase: reads the agent's sensors, sets agent.command and
// asks the world for actions through the world's own interface.
class Controller : public Plugin {
 public:
  // Once, before the first frame: look up sensors and world services here.
  virtual void bind(ControlContext& ctx) { (void)ctx; }
  virtual void control(ControlContext& ctx) = 0;
};

}  // namespace ves::plugin
