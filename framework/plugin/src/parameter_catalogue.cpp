#include "ves/plugin/parameter_catalogue.h"

#include "ves/open/parameter_path.h"
#include "ves/open/xml_writer.h"
#include "ves/plugin/kind.h"

namespace ves::plugin {
namespace {

ParamSpec withoutDefault(ParamSpec s) {  // a required attribute
  s.defaultValue.clear();
  return s;
}

// Settings of the scenario itself, with the schema's limits (scenario.xsd):
// the ones a parameter study varies. Other attributes can still be set by path.
const std::vector<std::pair<std::string, ParamSpec>>& coreSettings() {  // (element, attribute)
  static const std::vector<std::pair<std::string, ParamSpec>> s = {
      {"agents", withoutDefault(param::integer("count", 1, "number of agents", 1))},
      {"run", param::integer("seed", 1, "root seed of every random stream", 0)},
      {"run", param::integer("frames-max", 200000, "frames after which an unfinished run stops", 1)},
  };
  return s;
}

std::string stepOf(const open::Element& e) {
  const std::string id = open::identity(e);  // a sensor's label, a group's name
  return id.empty() ? e.name : e.name + "[" + id + "]";
}

void walk(const open::Element& e, const std::string& prefix, const Registry& registry,
          std::vector<SettableParameter>& out) {
  const std::string* plugin = e.attribute("plugin");
  if (plugin) {
    if (const PluginInfo* info = registry.forElement(e.name, *plugin)) {
      for (const ParamSpec& spec : info->params) {
        if (spec.code) continue;  // a script: the scenario's file names it, no client
        if (spec.name != kOtherParameters) {
          out.push_back({prefix + "." + spec.name, info->label, spec, e.attributeOr(spec.name, spec.defaultValue)});
          continue;
        }
        // Undeclared attributes the element has: text, as written.
        for (const auto& [name, value] : e.attributes) {
          if (name == "plugin" || name == "label") continue;
          bool declared = false;
          for (const ParamSpec& s : info->params) declared = declared || s.name == name;
          if (!declared) out.push_back({prefix + "." + name, info->label, param::text(name, value, spec.doc), value});
        }
      }
    }
  }
  for (const open::Element& c : e.children) {
    if (c.name == "vary") continue;  // per-agent overrides are addressed by their own paths
    walk(c, prefix.empty() ? stepOf(c) : prefix + "." + stepOf(c), registry, out);
  }
}

}  // namespace

std::vector<SettableParameter> settableParameters(const open::Element& scenario, const Registry& registry) {
  std::vector<SettableParameter> out;
  for (const auto& [element, spec] : coreSettings()) {
    const open::Element* e = scenario.child(element);
    if (!e) continue;
    out.push_back({element + "." + spec.name, "scenario", spec, e->attributeOr(spec.name, spec.defaultValue)});
  }
  for (const open::Element& c : scenario.children) walk(c, stepOf(c), registry, out);
  return out;
}

open::Element parametersDocument(const std::string& scenarioName, const std::vector<SettableParameter>& list) {
  open::Element doc;
  doc.name = "parameters";
  doc.setAttribute("scenario", scenarioName);
  for (const SettableParameter& p : list) {
    open::Element q;
    q.name = "parameter";
    q.text = p.spec.doc;
    q.setAttribute("path", p.path);
    q.setAttribute("owner", p.owner);
    q.setAttribute("type", std::string(typeName(p.spec.type)));
    q.setAttribute("value", p.value);
    if (!p.spec.defaultValue.empty()) q.setAttribute("default", p.spec.defaultValue);
    if (!p.spec.unit.empty()) q.setAttribute("unit", p.spec.unit);
    if (p.spec.min) q.setAttribute("min", open::formatDouble(*p.spec.min));
    if (p.spec.max) q.setAttribute("max", open::formatDouble(*p.spec.max));
    std::string choices;
    for (const std::string& c : p.spec.choices) choices += (choices.empty() ? "" : " ") + c;
    if (!choices.empty()) q.setAttribute("choices", choices);
    doc.children.push_back(std::move(q));
  }
  return doc;
}

}  // namespace ves::plugin
