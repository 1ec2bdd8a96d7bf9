#pragma once
// Actuators carry a controller's commands out on its own agent's body in the
// act phase, as ARGoS's actuators do. A controller finds them by label at
// bind() and sets their commands in the control phase; only the actuator
// touches the world, and only for the agent it was bound to.
#include <utility>

#include "ves/core/vec2.h"
#include "ves/core/world.h"
#include "ves/plugin/bind_context.h"
#include "ves/plugin/device.h"

namespace ves::plugin {

class Agent;

struct ActContext {
  core::World& world;
  const Agent& agent;
  // The velocity this agent's motion ends up asking of physics this frame
  // (world frame), for pictures and traces; motion actuators set it.
  core::Vec2& commandedVelocity;
};

class Actuator : public Device {
 public:
  virtual void bind(const BindContext& ctx) { (void)ctx; }
  virtual void act(ActContext& ctx) = 0;
  // False for one whose commands go to the world as they are given (a
  // gripper's requests): the act phase then skips it.
  virtual bool acts() const { return true; }
  // The agent has failed or paused this frame: drop the command, stand still.
  virtual void halt() {}
};

// Two wheels (ARGoS's differential-steering actuator, the foot-bot's and
// e-puck's): wheel speeds in world units a second, positive forward.
class DifferentialDriveActuator : public Actuator {
 public:
  virtual void setWheelSpeeds(double left, double right) = 0;
  // What it was last told (0, 0 before any command): for worlds that count
  // robots on the move, as ARGoS's loop functions do.
  virtual std::pair<double, double> wheelSpeeds() const = 0;
  // Field: wheels (left, right), written.
  std::vector<DeviceField> fields() const override;
  void writeField(std::size_t k, std::span<const double> in) override;
};

// A body that moves in any direction and turns on the spot (the thesis's
// agents): velocity in the body frame (x ahead, y to the left), spin in rad/s.
class HolonomicActuator : public Actuator {
 public:
  virtual void setVelocity(core::Vec2 bodyFrame, double spin = 0) = 0;
  // Field: velocity (ahead, left, spin), written.
  std::vector<DeviceField> fields() const override;
  void writeField(std::size_t k, std::span<const double> in) override;
};

}  // namespace ves::plugin
