#include "world_limits.h"

#include <algorithm>

#include "ves/open/document_error.h"
#include "ves/open/xml_writer.h"

namespace ves::plugin {

void checkAgentsFit(const open::Scenario& s, const core::WorldConfig& c) {
  const double side = std::min(c.maxX - c.minX, c.maxY - c.minY);
  for (const open::AgentSettings& g : s.groups) {
    if (g.size > side / 4) {
      const open::Origin& at = g.origin;
      throw open::DocumentError(at.source, at.line, at.column,
                                "agents of size " + open::formatDouble(g.size) + " do not fit this world: at most " +
                                    open::formatDouble(side / 4) + " (a quarter of its narrower side, " +
                                    open::formatDouble(side) + ")");
    }
    auto outside = [&](double x, double y) { return x < c.minX || x > c.maxX || y < c.minY || y > c.maxY; };
    const std::string extent = open::formatDouble(c.minX) + " " + open::formatDouble(c.minY) + " " + open::formatDouble(c.maxX) + " " +
                               open::formatDouble(c.maxY);
    if (g.region && (outside(g.region->minX, g.region->minY) || outside(g.region->maxX, g.region->maxY))) {
      const open::Origin& at = g.region->origin;
      throw open::DocumentError(at.source, at.line, at.column, "<place region> reaches outside the world (" + extent + ")");
    }
    for (const open::AgentPose& p : g.poses)
      if (outside(p.x, p.y))
        throw open::DocumentError(p.origin.source, p.origin.line, p.origin.column,
                                  "<pose> " + open::formatDouble(p.x) + " " + open::formatDouble(p.y) + " lies outside the world (" + extent + ")");
  }
}

void checkSpeeds(const std::vector<ParamSpec>& specs, const Params& params, const open::PluginUse& use,
                 const std::string& what, const open::AgentSettings& group, double timestep) {
  const double most = group.size / 2 / timestep;
  for (const ParamSpec& spec : specs) {
    if (spec.type != ParamType::real || !isSpeedUnit(spec.unit)) continue;
    const double v = params.real(spec.name);
    if (v <= most) continue;
    const std::string message = what + ": parameter '" + spec.name + "' " + open::formatDouble(v) + " " + spec.unit +
                                " moves an agent " + open::formatDouble(v * timestep) +
                                " a step, more than half its size; at most " + open::formatDouble(most) +
                                " at this timestep and agent size";
    if (const std::string* set = use.assignment(spec.name)) throw open::DocumentError(*set, message);
    throw open::DocumentError(use.origin.source, use.origin.line, use.origin.column, message);
  }
}

}  // namespace ves::plugin
