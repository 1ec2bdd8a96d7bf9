#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ves/plugin/kind.h"
#include "ves/plugin/params.h"
#include "ves/plugin/plugin.h"

namespace ves::plugin {

struct PluginInfo {
  Kind kind = Kind::sensor;
  std::string label;
  std::string doc;
  std::vector<ParamSpec> params;
  std::function<std::unique_ptr<Plugin>(const Params&)> create;
  std::string element;  // Kind::part: the world's scenario element that names it ("structure")
  std::string module;  // file it was loaded from
  // What users call its kind: the element for a world's part, else the kind.
  std::string kindWord() const { return kind == Kind::part ? element : std::string(kindName(kind)); }
  int abi = 0;         // VES_PLUGIN_ABI the plugin's own code was compiled with
};

}  // namespace ves::plugin
