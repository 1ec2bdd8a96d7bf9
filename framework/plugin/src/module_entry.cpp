// Linked into every plugin module (static library ves_plugin_entry): the two
// symbols the loader looks for, and the module's own registration list.
#include "ves/plugin/abi.h"
#include "ves/plugin/register.h"
#include "ves/plugin/registry.h"

namespace ves::plugin::detail {
std::vector<PluginInfo>& moduleRegistrations() {
  static std::vector<PluginInfo> list;
  return list;
}
}  // namespace ves::plugin::detail

extern "C" __attribute__((visibility("default"))) int ves_plugin_abi() { return VES_PLUGIN_ABI; }

extern "C" __attribute__((visibility("default"))) void ves_plugin_register(ves::plugin::Registry& registry,
                                                                            const char* module) {
  for (ves::plugin::PluginInfo info : ves::plugin::detail::moduleRegistrations()) {
    info.module = module;
    registry.add(std::move(info));
  }
}
