#pragma once
// Worlds for unit tests: a scenario of xml/scenarios with `--set` values,
// built with every plugin installed beside the binaries.
#include <memory>
#include <string>
#include <vector>

#include "ves/open/document_reader.h"
#include "ves/open/scenario_loader.h"
#include "ves/plugin/loader.h"
#include "ves/plugin/measure.h"
#include "ves/plugin/simulation.h"

namespace ves::tests {

inline const plugin::Registry& installedPlugins() {
  static plugin::Registry r = [] {
    plugin::Registry reg;
    plugin::Loader(plugin::Loader::defaultDirectories()).loadAll(reg);
    return reg;
  }();
  return r;
}

// The construction plugins' own rules for start positions, the slow zone and
// detector targets, which the thesis case overrides with the 2008 code's: for
// tests whose cases were worked out under them (`--set` values, in order).
inline std::vector<std::string> withPluginRules(std::vector<std::string> sets) {
  sets.insert(sets.end(), {"world.placement=uniform", "agents.controller.slow-zone=site-and-blocks",
                           "agents.controller.slow-radius=3", "agents.sensor[block].target-rule=track",
                           "agents.sensor[site].target-rule=track"});
  return sets;
}

inline open::Scenario scenario(const std::string& file, const std::vector<std::string>& sets) {
  static open::DocumentReader reader(open::defaultSchemaFile());
  return open::loadScenario(reader, std::string(VES_SOURCE_DIR) + "/xml/scenarios/" + file, sets);
}

inline std::unique_ptr<plugin::Simulation> world(const std::string& file, const std::vector<std::string>& sets) {
  return std::make_unique<plugin::Simulation>(scenario(file, sets), installedPlugins());
}

// A declared measure's value now (-1 when the run has none).
inline double metricNow(const plugin::Simulation& sim, const std::string& name) {
  for (const open::MetricResult& m : plugin::measure(sim))
    if (m.name == name) return m.value.value_or(-1);
  return -1;
}

// Agent `agent`'s value of an agent measure now (-1 when it has none).
inline double agentMetricNow(const plugin::Simulation& sim, const std::string& name, int agent) {
  for (const open::MetricResult& m : plugin::measure(sim))
    if (m.name == name && static_cast<std::size_t>(agent) < m.agents.size()) return m.agents[static_cast<std::size_t>(agent)].value_or(-1);
  return -1;
}

}  // namespace ves::tests
