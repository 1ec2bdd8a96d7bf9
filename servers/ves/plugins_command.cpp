// ves plugins [LABEL] [--xml]: the catalogue, with docs and parameters.
#include <iostream>

#include "commands.h"
#include "ves/open/xml_writer.h"
#include "ves/plugin/abi.h"
#include "ves/plugin/world_plugin.h"

namespace ves::cli {
namespace {

// What a world gives a scenario besides its parameters: its agents'
// devices, its measures, its overlays and its own faults (from an instance
// with the default parameters).
void printWorldOffer(const plugin::PluginInfo& p) {
  std::unique_ptr<plugin::Plugin> made;
  try {
    open::PluginUse use;
    use.element = "world";
    use.plugin = p.label;
    made = p.create(plugin::Params::resolve(p.params, use, "world (" + p.label + ")"));
  } catch (const std::exception&) {
    return;  // a world that needs more than its defaults to exist says nothing more
  }
  const auto* world = dynamic_cast<const plugin::WorldPlugin*>(made.get());
  if (!world) return;
  std::string line;
  for (const open::PluginUse& d : world->equipment()) line += (line.empty() ? "" : ", ") + d.element + " " + d.label + " (" + d.plugin + ")";
  if (!line.empty()) std::cout << "  every agent has: " << line << "\n";
  for (const plugin::MetricSpec& m : world->metrics())
    std::cout << "  measure " << m.name << (m.unit.empty() ? "" : " (" + m.unit + ")")
              << (m.scope == plugin::MetricSpec::Scope::agent ? ", each agent's" : "") << " — " << m.doc << "\n";
  for (const plugin::VisualOverlay& o : world->overlays()) std::cout << "  overlay " << o.name << " — " << o.doc << "\n";
  line.clear();
  for (const std::string& f : world->faultNames()) line += (line.empty() ? "" : ", ") + f;
  if (!line.empty()) std::cout << "  faults of its own: " << line << "\n";
}

void printText(const plugin::PluginInfo& p) {
  std::cout << p.kindWord() << " " << p.label << " — " << p.doc << "\n";
  for (const plugin::ParamSpec& s : p.params) {
    if (s.name == plugin::kOtherParameters) {
      std::cout << "    any other attribute (text) " << s.doc << "\n";
      continue;
    }
    std::cout << "    " << s.name << " (" << plugin::typeName(s.type) << ", default " << s.defaultValue;
    if (!s.unit.empty()) std::cout << " " << s.unit;
    if (s.min && s.max) std::cout << ", " << open::formatDouble(*s.min) << " to " << open::formatDouble(*s.max);
    else if (s.min) std::cout << ", at least " << open::formatDouble(*s.min);
    else if (s.max) std::cout << ", at most " << open::formatDouble(*s.max);
    std::cout << ") " << s.doc << "\n";
  }
  if (p.kind == plugin::Kind::world) printWorldOffer(p);
}

open::Element asElement(const plugin::PluginInfo& p) {
  open::Element e;
  e.name = "plugin";
  e.setAttribute("kind", p.kindWord());
  e.setAttribute("label", p.label);
  e.setAttribute("module", p.module);
  open::Element doc;
  doc.name = "doc";
  doc.text = p.doc;
  e.children.push_back(doc);
  const plugin::ParamSpec* others = nullptr;
  for (const plugin::ParamSpec& s : p.params) {
    if (s.name == plugin::kOtherParameters) {
      others = &s;
      continue;
    }
    open::Element q;
    q.name = "param";
    q.text = s.doc;
    q.setAttribute("name", s.name);
    q.setAttribute("type", std::string(plugin::typeName(s.type)));
    q.setAttribute("default", s.defaultValue);
    if (!s.unit.empty()) q.setAttribute("unit", s.unit);
    if (s.min) q.setAttribute("min", open::formatDouble(*s.min));
    if (s.max) q.setAttribute("max", open::formatDouble(*s.max));
    std::string choices;
    for (const std::string& c : s.choices) choices += (choices.empty() ? "" : " ") + c;
    if (!choices.empty()) q.setAttribute("choices", choices);
    e.children.push_back(q);
  }
  if (others) {
    open::Element o;
    o.name = "other-parameters";
    o.text = others->doc;
    e.children.push_back(o);
  }
  return e;
}

}  // namespace

void addPluginsCommand(CLI::App& app, CliContext& ctx, int& result) {
  auto* cmd = app.add_subcommand("plugins", "List plugins with their docs and parameters");
  auto label = std::make_shared<std::string>();
  auto xml = std::make_shared<bool>(false);
  cmd->add_option("label", *label, "show only this plugin");
  cmd->add_flag("--xml", *xml, "print the catalogue as a <plugins> document (xml/schema/plugins.xsd)");
  cmd->callback([&ctx, &result, label, xml] {
    result = guarded([&] {
      open::Element doc;
      doc.name = "plugins";
      doc.setAttribute("abi", std::to_string(VES_PLUGIN_ABI));
      int shown = 0;
      for (const plugin::PluginInfo* p : ctx.registry().all()) {
        if (!label->empty() && p->label != *label) continue;
        ++shown;
        if (*xml) doc.children.push_back(asElement(*p));
        else printText(*p);
      }
      if (!label->empty() && shown == 0) {
        std::cerr << "ves: no plugin labelled '" << *label << "' (ves plugins lists them)\n";
        return kBadInput;
      }
      if (*xml) std::cout << open::toXml(doc);
      return kOk;
    });
  });
}

}  // namespace ves::cli
