#pragma once
// Sensors run in the sense phase and only read the world. Controllers read
// them through one of the standard reading interfaces below, so a new sensor
// that implements one can replace a built-in without touching controllers.
#include <optional>
#include <span>

#include "ves/core/world.h"
#include "ves/plugin/bind_context.h"
#include "ves/plugin/device.h"

namespace ves::plugin {

class Agent;

struct SenseContext {
  const core::World& world;
  const Agent& agent;
};

class Sensor : public Device {
 public:
  // Once, after all of the agent's sensors and actuators exist and before
  // the first frame: look up sibling sensors here (they sense in declaration
  // order) and the world's services for this agent.
  virtual void bind(const BindContext& ctx) { (void)ctx; }
  virtual void sense(const SenseContext& ctx) = 0;
  // False for a sensor that answers when asked and keeps nothing per frame
  // (after bind): the sense phase then skips it, which 10,000 agents notice.
  virtual bool senses() const { return true; }
};

// One ray of a ray-set sensor, as last sensed.
struct RayReading {
  core::Vec2 origin;     // world frame
  core::Vec2 direction;  // unit
  double range = 0;
  core::RayHit hit;      // entity == kNoEntity when nothing within range
  int group = 0;         // sensor-defined (e.g. which face of the agent)
};

// Ray proximity, sonar rings, perimeter rays: a set of rays and first hits.
class RaySetSensor : public Sensor {
 public:
  virtual std::span<const RayReading> rays() const = 0;
  // Fields: distance (to the first hit, +inf when none), entity (hit, -1
  // when none) and direction (world frame), one a ray.
  std::vector<DeviceField> fields() const override;
  void readField(std::size_t k, std::span<double> out) const override;
};

// Proximity rings (ARGoS's foot-bot proximity sensor): one reading a ray, 0
// when nothing is within reach to 1 touching, at angles in the body's frame.
class ProximitySensor : public RaySetSensor {
 public:
  virtual std::span<const double> readings() const = 0;
  virtual std::span<const double> angles() const = 0;  // rad, body frame, counter-clockwise from ahead
  virtual std::span<const core::Vec2> directions() const = 0;  // the same angles as unit vectors
  // Fields: readings, one a ray; constants: angles, directions.
  std::vector<DeviceField> fields() const override;
  void readField(std::size_t k, std::span<double> out) const override;
  std::vector<DeviceConstant> constants() const override;
};

// Something found by a detector (e.g. a colour detector's current target).
struct Detection {
  core::EntityId entity = core::kNoEntity;
  core::Vec2 position;
  double distance = 0;
};

class DetectorSensor : public Sensor {
 public:
  virtual std::optional<Detection> detection() const = 0;
  // Drop the current target and pass over that entity for `ignoreFrames`.
  virtual void forget(std::uint64_t ignoreFrames = 0) = 0;
  // Fields: detected (1 or 0), entity (-1 when none), position (world
  // frame), distance.
  std::vector<DeviceField> fields() const override;
  void readField(std::size_t k, std::span<double> out) const override;
};

// The agent's own pose (ARGoS's positioning sensor): where it is, which way
// it faces and how it moves, in the world frame.
class PositioningSensor : public Sensor {
 public:
  struct Area {  // where an agent can be: the world's extents
    double minX = 0, minY = 0, maxX = 0, maxY = 0;
  };
  virtual core::Vec2 position() const = 0;
  virtual double heading() const = 0;       // rad, counter-clockwise from +x
  virtual core::Vec2 facing() const = 0;    // unit vector of heading()
  virtual core::Vec2 velocity() const = 0;  // world units a second, as the last physics step left it
  virtual Area area() const = 0;
  // Fields: position, heading, velocity; constants: area (x0, y0, x1, y1).
  std::vector<DeviceField> fields() const override;
  void readField(std::size_t k, std::span<double> out) const override;
  std::vector<DeviceConstant> constants() const override;

  // A world-frame vector in the agent's body frame (x ahead, y to the left),
  // and back; unchanged, bit for bit, for an agent facing +x.
  core::Vec2 toBody(core::Vec2 v) const {
    const core::Vec2 f = facing();
    if (f.x == 1 && f.y == 0) return v;
    return {v.x * f.x + v.y * f.y, -v.x * f.y + v.y * f.x};
  }
  core::Vec2 toWorld(core::Vec2 v) const {
    const core::Vec2 f = facing();
    if (f.x == 1 && f.y == 0) return v;
    return {v.x * f.x - v.y * f.y, v.x * f.y + v.y * f.x};
  }
};

// On/off sensors (holding a block, bumper pressed).
class BinarySensor : public Sensor {
 public:
  virtual bool active() const = 0;
  // Fields: active (1 or 0).
  std::vector<DeviceField> fields() const override;
  void readField(std::size_t k, std::span<double> out) const override;
};

}  // namespace ves::plugin
