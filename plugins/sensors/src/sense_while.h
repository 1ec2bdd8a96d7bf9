#pragma once
// A sensor's sense-while parameter: "always", LABEL or !LABEL of a binary
// sensor of the same agent; the sensor senses only while that one is on (or,
// with '!', off). Shared by the colour detector and the camera.
#include <string>

#include "ves/plugin/agent.h"

namespace ves::plugins::sensors {

class SenseWhile {
 public:
  // Throws std::invalid_argument for a '!' with no label.
  explicit SenseWhile(const std::string& text);
  void bind(const plugin::Agent& agent);  // looks the binary sensor up; a clear error if missing
  bool allows() const { return !gate_ || gate_->active() != invert_; }

 private:
  std::string label_;
  bool invert_ = false;
  const plugin::BinarySensor* gate_ = nullptr;
};

}  // namespace ves::plugins::sensors
