#pragma once
// Label-keyed catalogue of plugins, per kind. An object, not a global: the
// loader fills the one it is given.
#include <string_view>
#include <vector>

#include "ves/open/origin.h"
#include "ves/plugin/plugin_info.h"

namespace ves::plugin {

class Registry {
 public:
  void add(PluginInfo info);  // throws std::runtime_error on a duplicate label
  const PluginInfo* find(Kind kind, std::string_view label) const;
  // Throws open::DocumentError at `where`, listing the known labels.
  const PluginInfo& require(Kind kind, std::string_view label, const open::Origin& where) const;
  // A world's part plugin for scenario element `element` ("structure"):
  // the same, naming the element and its known labels.
  const PluginInfo* findPart(std::string_view element, std::string_view label) const;
  const PluginInfo& requirePart(std::string_view element, std::string_view label, const open::Origin& where) const;
  // The plugin a scenario element names: its kind from the element's name
  // (sensor, controller, ...), else a world part of that element.
  const PluginInfo* forElement(std::string_view element, std::string_view label) const;
  std::vector<const PluginInfo*> all() const;  // sorted by kind, then label
  std::vector<std::string> labels(Kind kind) const;
  // The plugin folders the loader searched, named when a label is unknown.
  void setSearched(std::vector<std::string> folders) { searched_ = std::move(folders); }

 private:
  std::vector<PluginInfo> items_;
  std::vector<std::string> searched_;
};

}  // namespace ves::plugin
