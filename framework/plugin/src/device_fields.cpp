// The standard device interfaces as fields of numbers (see device.h): what a
// group controller's arrays hold for each.
#include <algorithm>
#include <limits>

#include "ves/plugin/actuator.h"
#include "ves/plugin/sensor.h"

namespace ves::plugin {
namespace {
using F = DeviceField;
constexpr double kNone = -1;  // "no entity" in a field (kNoEntity does not fit a double's meaning)

double entityNumber(core::EntityId e) { return e == core::kNoEntity ? kNone : static_cast<double>(e); }
}  // namespace

std::vector<DeviceField> RaySetSensor::fields() const {
  const std::size_t n = rays().size();
  return {F::reading("distance", {n}, "world units", "distance to each ray's first hit (+inf when nothing within range)"),
          F::reading("entity", {n}, "", "entity each ray hit first (-1 when none)"),
          F::reading("direction", {n, 2}, "", "each ray's direction, world frame (unit vectors)")};
}
void RaySetSensor::readField(std::size_t k, std::span<double> out) const {
  const auto r = rays();
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (k == 2) {
      out[2 * i] = r[i].direction.x, out[2 * i + 1] = r[i].direction.y;
      continue;
    }
    out[i] = k == 0 ? (r[i].hit ? r[i].hit.distance : std::numeric_limits<double>::infinity()) : entityNumber(r[i].hit.entity);
  }
}

std::vector<DeviceField> ProximitySensor::fields() const {
  return {F::reading("readings", {readings().size()}, "", "each ray's reading: 0 nothing within reach to 1 touching")};
}
void ProximitySensor::readField(std::size_t, std::span<double> out) const {
  const auto r = readings();
  std::copy(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(std::min(r.size(), out.size())), out.begin());
}
std::vector<DeviceConstant> ProximitySensor::constants() const {
  const auto a = angles();
  const auto d = directions();
  DeviceConstant dirs{"directions", {}, {d.size(), 2}};
  for (const core::Vec2& v : d) dirs.values.insert(dirs.values.end(), {v.x, v.y});
  return {{"angles", {a.begin(), a.end()}, {}}, std::move(dirs)};
}

std::vector<DeviceField> DetectorSensor::fields() const {
  return {F::reading("detected", {}, "", "1 while something is detected, else 0"),
          F::reading("entity", {}, "", "what is detected (-1 when nothing)"),
          F::reading("position", {2}, "world units", "where it is, world frame"),
          F::reading("distance", {}, "world units", "how far it is")};
}
void DetectorSensor::readField(std::size_t k, std::span<double> out) const {
  const std::optional<Detection> d = detection();
  switch (k) {
    case 0: out[0] = d ? 1 : 0; break;
    case 1: out[0] = d ? entityNumber(d->entity) : kNone; break;
    case 2: out[0] = d ? d->position.x : 0, out[1] = d ? d->position.y : 0; break;
    default: out[0] = d ? d->distance : 0;
  }
}

std::vector<DeviceField> PositioningSensor::fields() const {
  return {F::reading("position", {2}, "world units", "where the agent is, world frame"),
          F::reading("heading", {}, "rad", "which way it faces, counter-clockwise from +x"),
          F::reading("velocity", {2}, "world units/s", "how it moves, world frame")};
}
void PositioningSensor::readField(std::size_t k, std::span<double> out) const {
  if (k == 1) {
    out[0] = heading();
    return;
  }
  const core::Vec2 v = k == 0 ? position() : velocity();
  out[0] = v.x, out[1] = v.y;
}
std::vector<DeviceConstant> PositioningSensor::constants() const {
  const Area a = area();
  return {{"area", {a.minX, a.minY, a.maxX, a.maxY}, {}}};
}

std::vector<DeviceField> BinarySensor::fields() const { return {F::reading("active", {}, "", "1 while on, else 0")}; }
void BinarySensor::readField(std::size_t, std::span<double> out) const { out[0] = active() ? 1 : 0; }

std::vector<DeviceField> DifferentialDriveActuator::fields() const {
  return {F::command("wheels", {2}, "world units/s", "left and right wheel speeds")};
}
void DifferentialDriveActuator::writeField(std::size_t, std::span<const double> in) { setWheelSpeeds(in[0], in[1]); }

std::vector<DeviceField> HolonomicActuator::fields() const {
  return {F::command("velocity", {3}, "world units/s, rad/s", "ahead, to the left (body frame) and spin")};
}
void HolonomicActuator::writeField(std::size_t, std::span<const double> in) { setVelocity({in[0], in[1]}, in[2]); }

}  // namespace ves::plugin
