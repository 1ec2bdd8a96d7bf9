#pragma once
// The plugin host: turns a Scenario into a running World. Every plugin label
// and parameter is checked before anything is built, so a bad scenario fails
// with one clear error before the first frame.
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <span>
#include <vector>

#include "ves/core/world.h"
#include "ves/open/scenario.h"
#include "ves/open/state.h"
#include "ves/plugin/agent.h"
#include "ves/plugin/group_controller.h"
#include "ves/plugin/registry.h"
#include "ves/plugin/script_policy.h"
#include "ves/plugin/world_plugin.h"

namespace ves::plugin {

class FaultSchedule;

class Simulation {
 public:
  // scripts: which program files the scenario may run (script_policy.h);
  // the user's own runs pass anywhere(), servers their folders.
  Simulation(const open::Scenario& scenario, const Registry& registry, ScriptPolicy scripts = ScriptPolicy::anywhere());  // throws open::DocumentError
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  void step();
  // From another thread while step() runs: asks every group controller to
  // end a call that runs on (GroupController::interrupt); the frame fails.
  void interrupt(const std::string& why);
  std::uint64_t frame() const { return world_->frame(); }
  bool completed() const { return worldPlugin_->completed(); }
  // Why the run can no longer complete (every agent failed, the world says
  // so), or nothing.
  std::optional<std::string> cannotComplete() const;

  core::World& world() { return *world_; }
  const core::World& world() const { return *world_; }
  std::span<Agent> agents() { return agents_; }
  std::span<const Agent> agents() const { return agents_; }
  WorldPlugin& worldPlugin() { return *worldPlugin_; }
  const WorldPlugin& worldPlugin() const { return *worldPlugin_; }
  const open::Scenario& scenario() const { return scenario_; }
  // The scripts this run read, for its checkpoints.
  const std::vector<ScriptUse>& scriptsUsed() const { return scripts_.used(); }

  open::State state(bool running = false) const;
  int threads() const;  // threads the sense and control phases run on

  // The controllers of whole groups (group_controller.h): one for each
  // plugin set whose controller is one, with its agents in ascending index.
  struct GroupControl {
    std::unique_ptr<GroupController> controller;
    std::vector<Agent*> agents;
    int group = 0;                    // which <agents> element
    std::vector<std::uint8_t> down;   // by position, this frame (with faults)
  };
  const std::vector<GroupControl>& groupControls() const { return groupControls_; }

 private:
  open::Scenario scenario_;
  ScriptPolicy scripts_;
  std::unique_ptr<WorldPlugin> worldPlugin_;
  std::unique_ptr<core::World> world_;
  std::vector<Agent> agents_;
  struct PluginSet;
  std::vector<std::unique_ptr<PluginSet>> sets_;  // [0]: the scenario's; others: <vary> copies
  std::vector<std::pair<int, std::size_t>> segments_;  // (first agent, index into sets_), ascending
  const PluginSet& pluginsOf(int agent) const;
  std::size_t setOf(int agent) const;  // index into sets_
  std::vector<GroupControl> groupControls_;
  void controlGroups(std::uint64_t frame);
  void standDown(Agent& a, std::uint64_t frame);  // a failed or paused agent: mode said, actuators halted
  std::deque<open::PluginUse> variedUses_;        // the copies' plugin uses (stable addresses)
  std::deque<open::PluginUse> equipmentUses_;     // the world's devices the scenario did not declare
  struct Devices { std::vector<const open::PluginUse*> sensors, actuators; };  // declared, then the world's
  std::vector<Devices> devices_;  // by group
  void planGroup(const open::AgentSettings& group, int first, const std::vector<open::PluginUse>& equipment,
                 const Registry& registry);
  std::unique_ptr<FaultSchedule> faults_;  // null without <faults> agent faults
  std::vector<std::uint8_t> failed_;      // by agent, as of the last act phase
  int failedCount_ = 0;
  bool down(int agent, std::uint64_t frame) const;
  struct Parallel;  // oneTBB stays out of this header
  std::unique_ptr<Parallel> parallel_;
};

}  // namespace ves::plugin
