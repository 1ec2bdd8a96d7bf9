#pragma once
// What the foraging world offers its robots' devices (bound at bind(), one
// robot each): the floor, the lights, whether a robot carries food, its LEDs,
// and the range-and-bearing medium's mailbox. A device writes only its own
// robot's slot; the world reads them in post, in robot order.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "message_medium.h"
#include "ves/core/entity.h"
#include "ves/core/vec2.h"

namespace ves::plugins::foraging {

struct Light {
  double x = 0, y = 0, z = 0;
  double intensity = 1;  // ARGoS's: distances are divided by it
  core::Colour colour{1, 0.85f, 0.1f, 1};
};

class Site {
 public:
  virtual ~Site() = default;
  // Grey level of the floor at p: the nest's grey, 0 on a food item, else 1.
  virtual double floorGrey(core::Vec2 p) const = 0;
  virtual std::span<const Light> lights() const = 0;
  virtual bool carrying(int robot) const = 0;
  virtual void setLed(int robot, core::Colour c) = 0;
  // This frame's outgoing message (delivered to listeners next frame).
  virtual void send(int robot, std::span<const std::uint8_t> data) = 0;
  // What robots sent last frame, and where they were; the robots' bodies, by robot.
  virtual const MessageMedium& medium() const = 0;
  virtual std::span<const core::EntityId> robotBodies() const = 0;
};

}  // namespace ves::plugins::foraging
