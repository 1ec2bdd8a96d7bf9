#include "ves/plugin/kind.h"

namespace ves::plugin {

std::string_view kindName(Kind k) {
  switch (k) {
    case Kind::world: return "world";
    case Kind::sensor: return "sensor";
    case Kind::controller: return "controller";
    case Kind::part: return "part";
    case Kind::avoidance: return "avoidance";
    case Kind::actuator: return "actuator";
  }
  return "?";
}

std::optional<Kind> kindFromName(std::string_view n) {
  for (Kind k : {Kind::world, Kind::sensor, Kind::controller, Kind::part, Kind::avoidance, Kind::actuator})
    if (kindName(k) == n) return k;
  return std::nullopt;
}

}  // namespace ves::plugin
