#pragma once
// Checkpoints of a running world: a <checkpoint> document (xml/schema/
// checkpoint.xsd) holding the scenario, the frame, every body's pose and
// velocity (for reading), the kernel's exact state (Bullet's included, as
// base64), every random stream and every plugin's state. Restored into a
// world built from the same scenario, it continues exactly as the saved one.
#include <filesystem>
#include <string>
#include <vector>

#include "ves/open/element.h"
#include "ves/plugin/script_policy.h"
#include "ves/plugin/simulation.h"

namespace ves::plugin {

const char* vesVersion();  // the VES release checkpoints record

// Empty when the world can be saved; else why not, in one line.
std::string checkpointProblem(const Simulation& sim);
// scenarioTree: the scenario the simulation was built from (with any --set applied).
open::Element saveCheckpoint(const Simulation& sim, const open::Element& scenarioTree);
// The scenario a checkpoint was made from; throws std::runtime_error for a
// checkpoint of another VES version.
open::Element checkpointScenario(const open::Element& checkpoint);
// What can be checked of a checkpoint before a world is built from it (its
// release, its kernel state's digest): a damaged one is refused before any
// of its scripts is read. Throws std::runtime_error.
void checkCheckpoint(const open::Element& checkpoint);
// The scripts the saved run read: the restored run may read only these,
// unchanged (ScriptPolicy::only).
std::vector<ScriptUse> checkpointScripts(const open::Element& checkpoint);
// The folder the saved scenario's relative files were found in, or `otherwise`.
std::filesystem::path checkpointDirectory(const open::Element& checkpoint, const std::filesystem::path& otherwise);
// Into a simulation just built from checkpointScenario(checkpoint). Throws
// std::runtime_error (one line) for a checkpoint that does not fit.
void restoreCheckpoint(Simulation& sim, const open::Element& checkpoint);

}  // namespace ves::plugin
