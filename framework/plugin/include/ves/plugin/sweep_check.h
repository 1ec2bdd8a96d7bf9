#pragma once
// Checks a sweep before any run starts: every axis path exists in the
// scenario, every value passes the schema and the plugins' parameter limits,
// the scenario builds at each axis value, and no axis chooses a script (a
// code parameter: a sweep's scripts are its scenario's). Used by `ves sweep`
// (to fail fast, locally) and by the computational engine (which trusts no
// client). Scripts are read as `scripts` allows, and compiled, never run.
#include <vector>

#include "ves/open/document_reader.h"
#include "ves/open/sweep.h"
#include "ves/plugin/registry.h"
#include "ves/plugin/script_policy.h"

namespace ves::plugin {

// Throws open::DocumentError naming the axis (file:line:col) and the value.
// Returns the scripts the sweep's runs will read.
std::vector<ScriptUse> checkSweep(const open::Sweep& sweep, const open::DocumentReader& reader, const Registry& registry,
                                  const ScriptPolicy& scripts = ScriptPolicy::anywhere());

}  // namespace ves::plugin
