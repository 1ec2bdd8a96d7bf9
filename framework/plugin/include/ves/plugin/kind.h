#pragma once
#include <optional>
#include <string_view>

namespace ves::plugin {

enum class Kind { world, sensor, controller, structure, avoidance, observer };

std::string_view kindName(Kind k);
std::optional<Kind> kindFromName(std::string_view name);  // also the scenario element names

}  // namespace ves::plugin
