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

void checkSweep(const open::Sweep& sweep, const open::DocumentReader& reader, const Registry& registry) {
  // The scenario alone first, so its own faults are not blamed on an axis.
  { Simulation base(scenarioOf(sweep, sweep.scenario), registry); }
  for (const open::SweepAxis& axis : sweep.axes) {
    for (const std::string& value : axis.values) {
      try {
        open::Element changed = sweep.scenario;
        open::applyAssignment(reader, changed, axis.path + "=" + value);
        Simulation check(scenarioOf(sweep, changed), registry);
      } catch (const open::DocumentError& e) {
        throw open::DocumentError(axis.where, "axis " + axis.path + " value " + value + ": " + e.message());
      }
    }
  }
  if (!sweep.legacyKept.empty()) {
    const open::SweepAxis& axis = sweep.axes[sweep.rangeAxis];
    try {
      open::Element changed = sweep.scenario;
      open::applyAssignment(reader, changed, axis.path + "=" + sweep.legacyKept);
      Simulation check(scenarioOf(sweep, changed), registry);
    } catch (const open::DocumentError& e) {
      throw open::DocumentError(axis.where, "legacy-kept " + sweep.legacyKept + " for " + axis.path + ": " + e.message());
    }
  }
}

}  // namespace ves::plugin
