#pragma once
// How messages name a plugin use: "sensor 'block' (colour-detector)".
#include <string>

#include "ves/open/scenario.h"

namespace ves::plugin {

inline std::string describe(const open::PluginUse& use) {
  std::string s = use.element;
  if (!use.label.empty()) s += " '" + use.label + "'";
  return s + " (" + use.plugin + ")";
}

}  // namespace ves::plugin
