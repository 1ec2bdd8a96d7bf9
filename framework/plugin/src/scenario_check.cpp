#include "ves/plugin/scenario_check.h"

#include <algorithm>
#include <set>

#include "describe_use.h"
#include "world_limits.h"

namespace ves::plugin {
namespace {

open::DocumentError at(const open::Origin& o, const std::string& message) {
  return open::DocumentError(o.source, o.line, o.column, message);
}

void checkUse(const Registry& r, Kind kind, const open::PluginUse& use, const open::Scenario& s, const open::AgentSettings* group,
              bool instance, std::vector<open::DocumentError>& out) {
  try {
    const PluginInfo& info = r.require(kind, use.plugin, use.origin);
    const Params params = Params::resolve(info.params, use, describe(use));
    if (kind == Kind::controller && group) checkSpeeds(info.params, params, use, describe(use), *group, s.run.timestep);
    if (instance) info.create(params);
  } catch (const open::DocumentError& e) {
    out.push_back(e);
  } catch (const std::exception& e) {
    out.push_back(at(use.origin, describe(use) + ": " + e.what()));
  }
}

}  // namespace

std::vector<open::DocumentError> pluginErrors(const open::Scenario& s, const Registry& r, std::size_t limit) {
  std::vector<open::DocumentError> out;
  // A world's instance is built by the run itself (it may read files).
  checkUse(r, Kind::world, s.world, s, nullptr, false, out);
  for (const open::AgentSettings& g : s.groups) {
    for (auto [uses, kind] : {std::pair{&g.sensors, Kind::sensor}, std::pair{&g.actuators, Kind::actuator}}) {
      std::set<std::string> seen;
      for (const open::PluginUse& u : *uses) {
        if (u.label.empty()) out.push_back(at(u.origin, u.element + " (" + u.plugin + ") needs a label so controllers can find it"));
        else if (!seen.insert(u.label).second) out.push_back(at(u.origin, "duplicate " + u.element + " label '" + u.label + "'"));
        checkUse(r, kind, u, s, &g, true, out);
      }
    }
    checkUse(r, Kind::controller, g.controller, s, &g, true, out);
    if (g.avoidance) checkUse(r, Kind::avoidance, *g.avoidance, s, &g, true, out);
  }
  std::stable_sort(out.begin(), out.end(), [](const open::DocumentError& a, const open::DocumentError& b) {
    return std::pair(a.line(), a.column()) < std::pair(b.line(), b.column());
  });
  if (out.size() > limit) out.erase(out.begin() + static_cast<std::ptrdiff_t>(limit), out.end());
  return out;
}

}  // namespace ves::plugin
