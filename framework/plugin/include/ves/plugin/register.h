#pragma once
// One macro registers a plugin class with its kind, label, one-line doc and
// parameter declarations:
//
//   VES_PLUGIN(sensor, SonarRing, "sonar-ring", "Ring of rays; first hit of each.",
//              ves::param::integer("rays", 18, "rays in the ring", 1, 720),
//              ves::param::real("range", 72.12, "ft", "length of each ray", 0.0))
//
// The class needs a constructor taking `const ves::plugin::Params&`.
#include <memory>
#include <type_traits>
#include <vector>

#include "ves/plugin/abi.h"
#include "ves/plugin/actuator.h"
#include "ves/plugin/avoidance.h"
#include "ves/plugin/controller.h"
#include "ves/plugin/group_controller.h"
#include "ves/plugin/plugin_info.h"
#include "ves/plugin/sensor.h"
#include "ves/plugin/world_plugin.h"

namespace ves::plugin::detail {

// Each module has its own list (hidden visibility), filled by static
// registrations as the module loads and handed to the loader's Registry.
__attribute__((visibility("hidden"))) std::vector<PluginInfo>& moduleRegistrations();

template <Kind K> struct KindBase { using type = Plugin; };
template <> struct KindBase<Kind::world> { using type = WorldPlugin; };
template <> struct KindBase<Kind::sensor> { using type = Sensor; };
template <> struct KindBase<Kind::controller> { using type = Controller; };
template <> struct KindBase<Kind::avoidance> { using type = Avoidance; };
template <> struct KindBase<Kind::actuator> { using type = Actuator; };

template <Kind K, class T>
struct Registration {
  static_assert(std::is_base_of_v<typename KindBase<K>::type, T> ||
                    (K == Kind::controller && std::is_base_of_v<GroupController, T>),
                "plugin class does not implement its kind's interface");
  Registration(const char* label, const char* doc, std::vector<ParamSpec> params, const char* element = "") {
    PluginInfo info;
    info.kind = K;
    info.element = element;
    info.label = label;
    info.doc = doc;
    info.params = std::move(params);
    info.abi = VES_PLUGIN_ABI;  // expanded in the plugin's own translation unit
    info.create = [](const Params& p) -> std::unique_ptr<Plugin> { return std::make_unique<T>(p); };
    moduleRegistrations().push_back(std::move(info));
  }
};

}  // namespace ves::plugin::detail

#define VES_PLUGIN_CAT2(a, b) a##b
#define VES_PLUGIN_CAT(a, b) VES_PLUGIN_CAT2(a, b)
#define VES_PLUGIN(kind, Class, label, doc, ...)                                                           \
  namespace {                                                                                              \
  const ::ves::plugin::detail::Registration<::ves::plugin::Kind::kind, Class> VES_PLUGIN_CAT(              \
      ves_registration_, __LINE__)(label, doc, std::vector<::ves::plugin::ParamSpec>{__VA_ARGS__});       \
  }

// A plugin of a world's own scenario element (the construction world's
// <structure plugin="...">): VES_WORLD_PART("structure", Class, "label", "doc", params...).
#define VES_WORLD_PART(element, Class, label, doc, ...)                                                    \
  namespace {                                                                                              \
  const ::ves::plugin::detail::Registration<::ves::plugin::Kind::part, Class> VES_PLUGIN_CAT(              \
      ves_registration_, __LINE__)(label, doc, std::vector<::ves::plugin::ParamSpec>{__VA_ARGS__}, element); \
  }
