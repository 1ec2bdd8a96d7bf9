#pragma once
// What sensors and actuators have in common: besides their typed interfaces
// (ProximitySensor::readings(), DifferentialDriveActuator::setWheelSpeeds()),
// each can show itself as named fields of numbers an agent, so a controller
// that works on a whole group at once (the `python` controller's NumPy
// arrays) can read and write any device without knowing its type. The
// standard interfaces declare their fields here once; a new device that
// implements none of them declares its own.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "ves/plugin/plugin.h"

namespace ves::plugin {

struct DeviceField {
  enum class Access { read, write };
  std::string name;                 // lower_snake_case
  std::vector<std::size_t> shape;   // an agent's values: {} one number, {24} a ring, {24, 2} vectors
  std::string unit, doc;
  Access access = Access::read;
  // A write field that is a request, not a standing command (a gripper's
  // pick-up): after each frame it is set back to this value, which means
  // "nothing asked".
  std::optional<double> idle;
  static DeviceField reading(std::string name, std::vector<std::size_t> shape, std::string unit, std::string doc) {
    return {std::move(name), std::move(shape), std::move(unit), std::move(doc), Access::read, std::nullopt};
  }
  static DeviceField command(std::string name, std::vector<std::size_t> shape, std::string unit, std::string doc,
                             std::optional<double> idle = std::nullopt) {
    return {std::move(name), std::move(shape), std::move(unit), std::move(doc), Access::write, idle};
  }
  std::size_t size() const {
    std::size_t n = 1;
    for (std::size_t d : shape) n *= d;
    return n;
  }
};

// Numbers that do not change during a run (a ring's ray angles).
struct DeviceConstant {
  std::string name;
  std::vector<double> values;
  std::vector<std::size_t> shape;  // empty: a flat list of values.size()
};

class Device : public Plugin {
 public:
  // Asked after bind(); the same for every agent of a plugin set.
  virtual std::vector<DeviceField> fields() const { return {}; }
  virtual std::vector<DeviceConstant> constants() const { return {}; }
  // Field k (a read field) now, into out (fields()[k].size() values, row-major).
  virtual void readField(std::size_t k, std::span<double> out) const { (void)k, (void)out; }
  // Field k (a write field) as this frame's command.
  virtual void writeField(std::size_t k, std::span<const double> in) { (void)k, (void)in; }
};

}  // namespace ves::plugin
