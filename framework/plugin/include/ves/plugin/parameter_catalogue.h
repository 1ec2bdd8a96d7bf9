#pragma once
// What a client may change in a loaded scenario with set(): every declared
// parameter of every plugin the scenario names (at its --set path, with its
// current value and limits) and the few run and agent settings researchers
// vary. The web view builds its form from it; `ves ctl parameters` prints it.
// A code parameter (param::script) is never in it: no client chooses a script.
#include <vector>

#include "ves/open/element.h"
#include "ves/plugin/params.h"
#include "ves/plugin/registry.h"

namespace ves::plugin {

struct SettableParameter {
  std::string path;   // a --set path, e.g. agents.sensor[block].range
  std::string owner;  // "scenario" for the run and agent settings, else the plugin's label
  ParamSpec spec;     // name = the attribute
  std::string value;  // as the scenario has it now (the default when absent)
};

// scenario: a schema-valid <scenario> whose plugins are in the registry.
std::vector<SettableParameter> settableParameters(const open::Element& scenario, const Registry& registry);

// The <parameters> document (xml/schema/parameters.xsd).
open::Element parametersDocument(const std::string& scenarioName, const std::vector<SettableParameter>& list);

}  // namespace ves::plugin
