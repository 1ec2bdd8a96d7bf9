#pragma once
// A controller that decides for a whole group of agents at once: one object
// for all the agents of an <agents> element (one more for each distinct set
// of <vary> among them), called once a frame with all of them. It sees what a
// per-agent Controller sees, for every agent of its group: their sensors and
// actuators, never the World. The `python` controller is one: a frame is one
// call into the interpreter with the group's readings as NumPy arrays.
//
// Group controllers run in the control phase after the per-agent ones, one
// after another (never two at once), on the thread that steps the world; the
// sense, act and physics phases stay parallel. A scenario names one as any
// controller: <controller plugin="...">; it registers with
// VES_PLUGIN(controller, ...).
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "ves/core/rng.h"
#include "ves/plugin/agent.h"
#include "ves/plugin/metric.h"
#include "ves/plugin/plugin.h"
#include "ves/plugin/script_policy.h"

namespace ves::plugin {

struct GroupContext {
  std::span<Agent* const> agents;    // in ascending index; "position" below is the place in this list
  std::uint64_t frame;               // the frame being run, from 1 (0 at bind)
  double timestep;                   // seconds a frame
  const core::SeedSequence& seeds;   // the run's random streams
  const std::string& group;          // the <agents> element's name ("" when unnamed)
  const std::filesystem::path& directory;  // the scenario's folder, where its relative files are
  // By position: 1 for an agent failed or paused this frame (its commands
  // are dropped after control()); empty when the scenario has no faults.
  std::span<const std::uint8_t> down;
  // The only way to a script a parameter names (param::script): it says
  // whether this run may read it, and whether it may run it (ves validate
  // only compiles). Valid at bind.
  ScriptPolicy* scripts = nullptr;
};

class GroupController : public Plugin {
 public:
  // Once, before the first frame, after every agent's devices are bound.
  virtual void bind(GroupContext& ctx) { (void)ctx; }
  // Once a frame: read the agents' sensors, set their actuators and modes.
  virtual void control(GroupContext& ctx) = 0;
  // Per-agent measures, as Controller::metrics(); metric() by position.
  virtual std::vector<MetricSpec> metrics() const { return {}; }
  virtual double metric(std::size_t position, std::size_t k) const { (void)position, (void)k; return 0; }
  // Why this controller cannot be checkpointed now ("" when it can); asked
  // only when savesState() is false.
  virtual std::string checkpointProblem() const { return ""; }
  // From another thread, while control() may be running: a server was asked
  // to pause, reset, load or stop and the frame has not ended for a while.
  // A controller whose call can run on (a script's endless loop) makes it
  // fail soon; the frame then fails as for any error. Nothing by default.
  virtual void interrupt(const std::string& why) { (void)why; }
};

}  // namespace ves::plugin
