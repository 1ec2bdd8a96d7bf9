#pragma once
// Numbers that pass their own checks but together describe a world Bullet
// cannot step meaningfully (agents larger than the arena, a speed that
// crosses a body in one step), refused with the reason before anything is built.
#include <vector>

#include "ves/core/world.h"
#include "ves/open/scenario.h"
#include "ves/plugin/params.h"

namespace ves::plugin {

// Every group's agents must fit the region the world's grid covers (a quarter
// of its narrower side), and a group's <place> region lie inside it.
void checkAgentsFit(const open::Scenario& scenario, const core::WorldConfig& config);

// Every speed parameter (isSpeedUnit) of `use` moves an agent at most half
// its size per step.
void checkSpeeds(const std::vector<ParamSpec>& specs, const Params& params, const open::PluginUse& use,
                 const std::string& what, const open::AgentSettings& group, double timestep);

}  // namespace ves::plugin
