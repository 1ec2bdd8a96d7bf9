#pragma once
// The foraging world's devices, as ARGoS's foot-bot has them and its
// controllers see them (ci_footbot_light_sensor.h, ci_footbot_motor_ground_sensor.h,
// ci_range_and_bearing_{sensor,actuator}.h, ci_leds_actuator.h). Each is bound
// to one robot; a C++ controller finds them by label with these interfaces, a
// Python one through their fields.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "ves/core/entity.h"
#include "ves/plugin/actuator.h"
#include "ves/plugin/sensor.h"

namespace ves::foraging {

// A ring of light readings (0 nothing to 1 saturated) at angles in the body
// frame, counter-clockwise from ahead.
class LightSensor : public plugin::Sensor {
 public:
  virtual std::span<const double> readings() const = 0;
  virtual std::span<const double> angles() const = 0;
  std::vector<plugin::DeviceField> fields() const override;
  std::vector<plugin::DeviceConstant> constants() const override;
  void readField(std::size_t k, std::span<double> out) const override;
};

// The floor's grey level under each of the four motor-ground sensors (1
// white, 0 black, 0.5 grey): front left, back left, back right, front right.
class GroundSensor : public plugin::Sensor {
 public:
  virtual const std::array<double, 4>& readings() const = 0;
  std::vector<plugin::DeviceField> fields() const override;
  void readField(std::size_t k, std::span<double> out) const override;
};

// One message heard this frame: from whom it came, how far (cm, as ARGoS
// gives it) and at what bearing (rad, body frame), and its bytes.
struct Packet {
  double range = 0;    // cm
  double bearing = 0;  // rad, counter-clockwise from ahead, within [-pi, pi]
  std::vector<std::uint8_t> data;
};

class RangeAndBearingSensor : public plugin::Sensor {
 public:
  virtual std::span<const Packet> packets() const = 0;
  // At most maxPackets(), nearest first. Fields: heard (how many), and for
  // each row range, bearing and the bytes (unused rows 0; see the sensor's doc).
  std::vector<plugin::DeviceField> fields() const override;
  void readField(std::size_t k, std::span<double> out) const override;
  virtual std::size_t messageSize() const = 0;
  virtual std::size_t maxPackets() const = 0;  // rows in the fields
};

class RangeAndBearingActuator : public plugin::Actuator {
 public:
  virtual void setData(std::size_t byte, std::uint8_t value) = 0;
  virtual void clearData() = 0;
  virtual std::size_t messageSize() const = 0;
  std::vector<plugin::DeviceField> fields() const override;
  void writeField(std::size_t k, std::span<const double> in) override;
};

// All the ring's LEDs one colour (ARGoS's SetAllColors).
class LedsActuator : public plugin::Actuator {
 public:
  virtual void setColour(core::Colour c) = 0;
  std::vector<plugin::DeviceField> fields() const override;
  void writeField(std::size_t k, std::span<const double> in) override;
};

}  // namespace ves::foraging
