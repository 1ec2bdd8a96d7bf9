// The foraging devices as fields of numbers, for group controllers' arrays.
#include <algorithm>

#include "ves/foraging/devices.h"

namespace ves::foraging {
using F = plugin::DeviceField;

std::vector<F> LightSensor::fields() const {
  return {F::reading("readings", {readings().size()}, "", "each light sensor's reading: 0 nothing to 1 saturated")};
}
std::vector<plugin::DeviceConstant> LightSensor::constants() const {
  const auto a = angles();
  return {{"angles", {a.begin(), a.end()}, {}}};
}
void LightSensor::readField(std::size_t, std::span<double> out) const {
  const auto r = readings();
  std::copy(r.begin(), r.end(), out.begin());
}

std::vector<F> GroundSensor::fields() const {
  return {F::reading("readings", {4}, "", "floor grey under each motor-ground sensor (1 white, 0.5 grey, 0 black)")};
}
void GroundSensor::readField(std::size_t, std::span<double> out) const { std::copy(readings().begin(), readings().end(), out.begin()); }

std::vector<F> RangeAndBearingSensor::fields() const {
  const std::size_t n = maxPackets(), bytes = messageSize();
  return {F::reading("heard", {}, "", "messages heard this frame (at most max-packets, the nearest first)"),
          F::reading("range", {n}, "cm", "each message's distance (0 in unused rows)"),
          F::reading("bearing", {n}, "rad", "each message's bearing, body frame"),
          F::reading("data", {n, bytes}, "", "each message's bytes")};
}
void RangeAndBearingSensor::readField(std::size_t k, std::span<double> out) const {
  const auto p = packets();
  std::fill(out.begin(), out.end(), 0.0);
  if (k == 0) {
    out[0] = static_cast<double>(p.size());
    return;
  }
  const std::size_t rows = std::min(p.size(), maxPackets()), bytes = messageSize();
  for (std::size_t i = 0; i < rows; ++i) {
    if (k == 1) out[i] = p[i].range;
    else if (k == 2) out[i] = p[i].bearing;
    else
      for (std::size_t b = 0; b < bytes && b < p[i].data.size(); ++b) out[i * bytes + b] = p[i].data[b];
  }
}

std::vector<F> RangeAndBearingActuator::fields() const {
  return {F::command("data", {messageSize()}, "", "the message's bytes (0-255), sent every frame until changed")};
}
void RangeAndBearingActuator::writeField(std::size_t, std::span<const double> in) {
  for (std::size_t b = 0; b < in.size(); ++b) setData(b, static_cast<std::uint8_t>(std::clamp(in[b], 0.0, 255.0)));
}

std::vector<F> LedsActuator::fields() const {
  return {F::command("colour", {3}, "", "red, green, blue from 0 to 1")};
}
void LedsActuator::writeField(std::size_t, std::span<const double> in) {
  setColour({static_cast<float>(std::clamp(in[0], 0.0, 1.0)), static_cast<float>(std::clamp(in[1], 0.0, 1.0)),
             static_cast<float>(std::clamp(in[2], 0.0, 1.0)), 1.0f});
}

}  // namespace ves::foraging
