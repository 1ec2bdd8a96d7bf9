#include "report_labels.h"

#include <cmath>
#include <optional>

#include "ves/open/parameter_path.h"
#include "ves/open/value_text.h"
#include "ves/plugin/kind.h"

namespace ves::cli {
namespace {

std::string unitOf(const std::string& path, const open::Element* scenario, const plugin::Registry& registry) {
  if (!scenario) return "";
  try {
    const open::ParameterPath p = open::ParameterPath::parse(path);
    const open::Element* e = open::findElement(*scenario, p);
    if (!e) return "";
    const std::string* plugin = e->attribute("plugin");
    if (!plugin) return "";
    if (const plugin::PluginInfo* info = registry.forElement(e->name, *plugin))
      for (const plugin::ParamSpec& s : info->params)
        if (s.name == p.attribute) return s.unit;
  } catch (const std::exception&) {
  }
  return "";
}

// agents.sensor[block].range -> "block-sensor range"; agents.count -> "number of agents".
std::string words(const std::string& path) {
  if (path.ends_with(".count") && path.find('.') == path.rfind('.')) return "number of " + path.substr(0, path.find('.'));
  std::string out, rest = path.starts_with("agents.") ? path.substr(7) : path;
  for (std::size_t at = 0; at <= rest.size();) {
    std::size_t dot = rest.find('.', at);
    if (dot == std::string::npos) dot = rest.size();
    std::string seg = rest.substr(at, dot - at);
    if (const auto open = seg.find('['); open != std::string::npos && seg.ends_with("]"))
      seg = seg.substr(open + 1, seg.size() - open - 2) + "-" + seg.substr(0, open);
    out += (out.empty() ? "" : " ") + seg;
    at = dot + 1;
  }
  return out;
}

}  // namespace

ReportLabels reportLabels(const std::string& xPath, const std::string& yPath, const std::string& sweepDocument,
                          const open::DocumentReader& reader, const plugin::Registry& registry) {
  std::optional<open::Element> sweep;
  const open::Element* scenario = nullptr;
  if (!sweepDocument.empty()) {
    try {
      sweep = reader.readString(sweepDocument, "the sweep's document", "sweep");
      scenario = sweep->child("scenario");
    } catch (const std::exception&) {
      scenario = nullptr;  // labels from the paths alone
    }
  }
  auto label = [&](const std::string& path) {
    if (path.empty()) return std::string();
    // Elements of the scenario itself, not plugin parameters: their own words and units.
    static const std::pair<const char*, const char*> kOwn[] = {
        {"structure.plugin", "block kind (structure plugin)"},
        {"faults.agent-failure", "agent failures (per agent per simulated minute)"},
        {"faults.pause-rate", "pauses (per agent per simulated minute)"},
        {"faults.pause-seconds", "pause length (s)"},
        {"faults.message-loss", "block messages lost (chance)"},
        {"faults.misread", "labels misread (chance)"}};
    for (const auto& [p, words] : kOwn)
      if (path == p) return std::string(words);
    const std::string unit = unitOf(path, scenario, registry);
    return words(path) + (unit.empty() ? "" : " (" + unit + ")");
  };
  double step = 1.0 / 60.0;
  if (scenario)
    if (const open::Element* run = scenario->child("run"))
      if (const std::string* t = run->attribute("timestep")) step = open::toDouble(*t).value_or(step);
  char hz[32];
  std::snprintf(hz, sizeof hz, "%g", std::round(1.0 / step * 100) / 100);
  return {label(xPath), label(yPath), std::string("time to completion (frames; ") + hz + " frames = 1 s)",
          std::string(hz) + " frames = 1 s"};
}

}  // namespace ves::cli
