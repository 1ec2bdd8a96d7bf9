#pragma once
// Every plugin fault of a scenario at once, for ves validate: each plugin use
// (world, sensors, controller, avoidance) is checked on its own — its label,
// its parameters, its speeds, one instance built — so a second mistake is
// reported with the first. Building the run (plugin::Simulation) then checks
// what needs the whole world, and stops at its first fault.
#include <cstddef>
#include <vector>

#include "ves/open/document_error.h"
#include "ves/open/scenario.h"
#include "ves/plugin/registry.h"

namespace ves::plugin {

// In file order (line, then column); at most `limit`.
std::vector<open::DocumentError> pluginErrors(const open::Scenario& scenario, const Registry& registry, std::size_t limit);

}  // namespace ves::plugin
