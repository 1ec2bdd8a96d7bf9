#include "sense_while.h"

#include <stdexcept>

namespace ves::plugins::sensors {

SenseWhile::SenseWhile(const std::string& when) {
  if (when == "always") return;
  invert_ = when.starts_with('!');
  label_ = invert_ ? when.substr(1) : when;
  if (label_.empty()) throw std::invalid_argument("sense-while must be 'always', LABEL or !LABEL");
}

void SenseWhile::bind(const plugin::Agent& agent) {
  if (!label_.empty()) gate_ = &agent.requireSensor<plugin::BinarySensor>(label_, "sense-while");
}

}  // namespace ves::plugins::sensors
