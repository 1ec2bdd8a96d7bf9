#pragma once
// Checks a sweep before any run starts: every axis path exists in the
// scenario, every value passes the schema and the plugins' parameter limits,
// and the scenario builds at each axis value. Used by `ves sweep` (to fail
// fast, locally) and by the computational engine (which trusts no client).
#include "ves/open/document_reader.h"
#include "ves/open/sweep.h"
#include "ves/plugin/registry.h"

namespace ves::plugin {

// Throws open::DocumentError naming the axis (file:line:col) and the value.
void checkSweep(const open::Sweep& sweep, const open::DocumentReader& reader, const Registry& registry);

}  // namespace ves::plugin
