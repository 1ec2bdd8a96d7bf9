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
#include "ves/plugin/metric.h"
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
  // Faults of its own a scenario's <faults> may set (attributes its schema
  // fragment declares; the world reads them from Scenario::faults->world).
  virtual std::vector<std::string> faultNames() const { return {}; }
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
  // How far a run got, in the world's words ("12 of 24 blocks placed"), for
  // the reason a run did not complete; empty: nothing to say.
  virtual std::string progressText() const { return {}; }
  // The same in a few characters, for a picture's HUD ("blocks 12/24").
  virtual std::string progressBrief() const { return progressText(); }
  // The world's measures, its first the one `ves report` tabulates unless
  // told otherwise; measure() gives their values now (agent metrics by agent
  // index; `frame` is the frame just run).
  virtual std::vector<MetricSpec> metrics() const { return {}; }
  virtual void measure(std::uint64_t frame, MetricValues& out) const { (void)frame, (void)out; }
  // What entity `id` is to pictures (agents are drawn by mode whatever this says).
  virtual EntityRole roleOf(core::EntityId id) const { (void)id; return EntityRole::plain; }
  // Overlays this world draws when asked (--overlay NAME).
  virtual std::vector<VisualOverlay> overlays() const { return {}; }
  // Extra things to draw (floor shading, markers, overlays); entities are drawn anyway.
  virtual void visuals(const VisualRequest& request, Visuals& out) const { (void)request; (void)out; }
};

}  // namespace ves::plugin
