#pragma once
// A world plugin builds the arena and everything in it from the scenario, and
// owns the world's rules (what an agent may do, when the run is complete).
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "ves/core/world.h"
#include "ves/open/scenario.h"
#include "ves/plugin/plugin.h"
#include "ves/plugin/visuals.h"

namespace ves::plugin {

class Agent;
class Registry;

struct BuildContext {
  core::World& world;
  const open::Scenario& scenario;
  const Registry& registry;
};

// One device of a world's equipment: element "sensor" or "actuator".
inline open::PluginUse device(std::string element, std::string label, std::string plugin,
                              std::vector<std::pair<std::string, std::string>> parameters = {}) {
  open::PluginUse u;
  u.element = std::move(element);
  u.label = std::move(label);
  u.plugin = std::move(plugin);
  u.parameters = std::move(parameters);
  return u;
}

class WorldPlugin : public Plugin {
 public:
  // Names of the scenario elements this world takes beyond <world> and
  // <agents> (declared in its schema fragment, worlds/NAME.xsd); any other
  // world part in a scenario is refused before anything is built.
  virtual std::vector<std::string> partNames() const { return {}; }
  // Extents and timing, known before the World exists. Throws
  // open::DocumentError for a scenario this world cannot build.
  virtual core::WorldConfig configure(const open::Scenario& scenario, const Registry& registry) = 0;
  // Creates the world's entities and systems; returns the agents' bodies.
  virtual std::vector<core::EntityId> build(BuildContext& ctx) = 0;
  // The devices every agent of this world is built with (its drive, its
  // positioning sensor, a gripper): plugin uses with element "sensor" or
  // "actuator". A scenario's <sensor> or <actuator> of the same label takes
  // the place of one (to add noise, or another drive).
  virtual std::vector<open::PluginUse> equipment() const { return {}; }
  // Called once all agents exist, before the first frame.
  virtual void bindAgents(std::span<Agent> agents) { (void)agents; }

  // A world without a goal (e.g. diffusion) runs to its frame limit, and
  // reaching it is a complete run.
  virtual bool hasGoal() const { return true; }
  virtual bool completed() const = 0;
  // Why the goal can no longer be reached (e.g. a broken rule, blocks lost
  // with failed agents), or nothing; `failed` flags agents that failed for
  // good. The run then ends, not complete, with this reason.
  virtual std::optional<std::string> cannotComplete(std::span<const std::uint8_t> failed) const {
    (void)failed;
    return std::nullopt;
  }
  virtual int progress() const = 0;  // units of work done (blocks placed)
  virtual int total() const = 0;     // units of work in all
  virtual int agentScore(int agentIndex) const { (void)agentIndex; return 0; }
  virtual bool agentHolding(int agentIndex) const { (void)agentIndex; return false; }
  // Extra things to draw (floor shading, markers, overlays); entities are drawn anyway.
  virtual void visuals(const VisualRequest& request, Visuals& out) const { (void)request; (void)out; }
};

}  // namespace ves::plugin
