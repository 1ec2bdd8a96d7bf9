#pragma once
// What a sensor or actuator sees once, before the first frame. Sensors and
// actuators are the robot's devices, the simulated side of ARGoS's control
// interface: they may use the world plugin's services for their own agent (a
// gripper asks the construction world to pick a block up). Controllers reach
// only devices, never the world.
#include <string_view>

#include "ves/core/world.h"
#include "ves/plugin/kind.h"

namespace ves::plugin {

class Agent;
class WorldPlugin;

struct BindContext {
  const Agent& agent;
  std::string_view label;  // this device's label
  Kind kind;               // Kind::sensor or Kind::actuator
  WorldPlugin& worldPlugin;
  const core::World& world;
};

}  // namespace ves::plugin
