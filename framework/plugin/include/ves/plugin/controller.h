#pragma once
// Controllers see their agent's devices only, as in ARGoS's control
// interface: they read sensors and write actuators, both found by label at
// bind(). No World and no world plugin reach a controller, so one written
// against sensor and actuator interfaces runs on any world that offers them
// and could be moved to a robot.
#include <cstdint>

#include "ves/core/rng.h"
#include "ves/plugin/agent.h"
#include "ves/plugin/metric.h"
#include "ves/plugin/plugin.h"

namespace ves::plugin {

struct ControlContext {
  Agent& agent;                      // its sensors, actuators and reported mode
  std::uint64_t frame;               // the frame being run, from 1 (0 at bind)
  double timestep;                   // seconds a frame
  const core::SeedSequence& seeds;   // the run's random streams: seeds.stream(purpose, agent.index())
};

// Runs in the control phase, in parallel over agents: each controller touches
// only its own agent's devices.
class Controller : public Plugin {
 public:
  // Once, before the first frame: look up sensors and actuators here.
  virtual void bind(ControlContext& ctx) { (void)ctx; }
  virtual void control(ControlContext& ctx) = 0;
  // Per-agent measures of this controller (Scope::agent, whatever they say),
  // and each one's value for its agent now, by position.
  virtual std::vector<MetricSpec> metrics() const { return {}; }
  virtual double metric(std::size_t k) const { (void)k; return 0; }
};

}  // namespace ves::plugin
