#include "world_limits.h"

#include <algorithm>

#include "ves/open/document_error.h"
#include "ves/open/xml_writer.h"

namespace ves::plugin {

void checkAgentsFit(const open::Scenario& s, const core::WorldConfig& c) {
  const double side = std::min(c.maxX - c.minX, c.maxY - c.minY);
  if (s.agents.size > side / 4) {
    const open::Origin& at = s.agents.origin;
    throw open::DocumentError(at.source, at.line, at.column,
                              "agents of size " + open::formatDouble(s.agents.size) + " do not fit this world: at most " +
                                  open::formatDouble(side / 4) + " (a quarter of its narrower side, " +
                                  open::formatDouble(side) + ")");
  }
}

void checkSpeeds(const std::vector<ParamSpec>& specs, const Params& params, const open::PluginUse& use,
                 const std::string& what, const open::Scenario& s) {
  const double most = s.agents.size / 2 / s.run.timestep;
  for (const ParamSpec& spec : specs) {
    if (spec.type != ParamType::real || !isSpeedUnit(spec.unit)) continue;
    const double v = params.real(spec.name);
    if (v <= most) continue;
    const std::string message = what + ": parameter '" + spec.name + "' " + open::formatDouble(v) + " " + spec.unit +
                                " moves an agent " + open::formatDouble(v * s.run.timestep) +
                                " a step, more than half its size; at most " + open::formatDouble(most) +
                                " at this timestep and agent size";
    if (const std::string* set = use.assignment(spec.name)) throw open::DocumentError(*set, message);
    throw open::DocumentError(use.origin.source, use.origin.line, use.origin.column, message);
  }
}

}  // namespace ves::plugin
