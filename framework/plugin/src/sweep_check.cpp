#include "ves/plugin/sweep_check.h"

#include "ves/open/document_error.h"
#include "ves/open/scenario.h"
#include "ves/open/scenario_loader.h"
#include "ves/plugin/simulation.h"

namespace ves::plugin {

namespace {
// The scenario as a run of the sweep builds it: its own files found where the sweep says.
open::Scenario scenarioOf(const open::Sweep& sweep, const open::Element& tree) {
  open::Scenario s = open::Scenario::fromElement(tree);
  if (!sweep.scenarioDirectory.empty()) s.directory = sweep.scenarioDirectory;
  return s;
}
}  // namespace

std::vector<ScriptUse> checkSweep(const open::Sweep& sweep, const open::DocumentReader& reader, const Registry& registry,
                                  const ScriptPolicy& scripts) {
  ScriptPolicy compiled = scripts;
  compiled.compileOnly();
  // The scenario alone first, so its own faults are not blamed on an axis.
  const open::Scenario base = scenarioOf(sweep, sweep.scenario);
  std::vector<ScriptUse> used;
  {
    Simulation check(base, registry, compiled);
    used = check.scriptsUsed();
  }
  const std::vector<std::string> code = codeParameterValues(base, registry);
  auto checkAt = [&](const open::SweepAxis& axis, const std::string& value, const std::string& what) {
    bool choosesCode = false;
    try {
      open::Element changed = sweep.scenario;
      open::applyAssignment(reader, changed, axis.path + "=" + value);
      const open::Scenario s = scenarioOf(sweep, changed);
      choosesCode = codeParameterValues(s, registry) != code;
      if (!choosesCode) Simulation check(s, registry, compiled);
    } catch (const open::DocumentError& e) {
      throw open::DocumentError(axis.where, what + ": " + e.message());
    }
    if (choosesCode)
      throw open::DocumentError(axis.where, "axis " + axis.path + " names a script to run; a sweep's scripts are its scenario's, never an axis's");
  };
  for (const open::SweepAxis& axis : sweep.axes)
    for (const std::string& value : axis.values) checkAt(axis, value, "axis " + axis.path + " value " + value);
  if (!sweep.legacyKept.empty()) {
    const open::SweepAxis& axis = sweep.axes[sweep.rangeAxis];
    checkAt(axis, sweep.legacyKept, "legacy-kept " + sweep.legacyKept + " for " + axis.path);
  }
  return used;
}

}  // namespace ves::plugin
