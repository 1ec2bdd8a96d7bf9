#pragma once
#include <optional>
#include <string_view>

namespace ves::plugin {

// No observer kind: what watches a run (traces, renderers, placements) is the
// runner's (RunOptions::afterFrame), because an observer a scenario could name
// would let a document sent to a server write files there.
// part: a plugin a world plugin loads for one of its own scenario elements
// (the construction world's <structure plugin="...">); PluginInfo::element
// names that element.
enum class Kind { world, sensor, controller, part, avoidance, actuator };

std::string_view kindName(Kind k);
std::optional<Kind> kindFromName(std::string_view name);  // also the scenario element names

}  // namespace ves::plugin
