#pragma once
#include <optional>

#include "ves/core/vec2.h"
#include "ves/plugin/agent.h"
#include "ves/plugin/plugin.h"

namespace ves::plugin {

struct SteerRequest {
  core::Vec2 origin;                                // the agent's position
  std::optional<core::Vec2> target;                // where the controller wants to go
  core::EntityId targetEntity = core::kNoEntity;   // not an obstacle
  double attraction = 1.0;                          // magnitude of the target force
  core::Vec2 heading{1, 0};                         // current direction of travel (unit)
  core::Vec2 velocity;                              // the agent's velocity (its positioning sensor's)
};

// Obstacle avoidance: turns a wish into a unit direction of travel. Called by
// controllers in the control phase; keeps per-agent state (one per agent).
class Avoidance : public Plugin {
 public:
  virtual void bind(const Agent& agent) { (void)agent; }
  virtual core::Vec2 steer(const Agent& agent, const SteerRequest& request) = 0;
};

}  // namespace ves::plugin
