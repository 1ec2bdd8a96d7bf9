#pragma once
// An agent: one body in the world with its sensors and actuators (by label),
// controller and optional avoidance. The controller reads the sensors and
// sets the actuators' commands in the control phase; the actuators carry them
// out in the act phase.
#include <memory>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <utility>
#include <vector>

#include "ves/core/world.h"
#include "ves/plugin/actuator.h"
#include "ves/plugin/sensor.h"

namespace ves::plugin {

class Controller;
class Avoidance;
class Simulation;

class Agent {
 public:
  Agent(int index, core::EntityId body, int group = 0);
  ~Agent();
  Agent(Agent&&) noexcept;
  Agent& operator=(Agent&&) noexcept;

  int index() const { return index_; }  // across groups, in document order
  int group() const { return group_; }  // which <agents> element, from 0
  core::EntityId body() const { return body_; }
  // The host's views of the body (controllers have no World: they use a
  // positioning sensor).
  core::Vec2 position(const core::World& w) const {
    const auto& b = w.entities()[body_].box;
    return {b.x, b.y};
  }
  double heading(const core::World& w) const { return w.entities()[body_].box.yaw; }  // rad
  core::Vec2 facing(const core::World& w) const {  // unit vector of heading()
    const auto& b = w.entities()[body_].box;
    return {b.cosYaw, b.sinYaw};
  }

  // The sensor with this label if it implements S, else nullptr.
  template <class S>
  S* sensor(std::string_view label) const {
    for (const auto& [l, s] : sensors_)
      if (l == label) return dynamic_cast<S*>(s.get());
    return nullptr;
  }
  // As sensor(), but a missing or mistyped sensor is a clear error at bind time.
  template <class S>
  S& requireSensor(std::string_view label, std::string_view who) const {
    if (S* s = sensor<S>(label)) return *s;
    throw std::runtime_error(std::string(who) + " needs a sensor labelled '" + std::string(label) +
                             "' of the right kind; the agent has: " + sensorLabels());
  }
  std::string sensorLabels() const;

  // The actuator with this label if it implements A, else nullptr.
  template <class A>
  A* actuator(std::string_view label) const {
    for (const auto& [l, x] : actuators_)
      if (l == label) return dynamic_cast<A*>(x.get());
    return nullptr;
  }
  template <class A>
  A& requireActuator(std::string_view label, std::string_view who) const {
    if (A* x = actuator<A>(label)) return *x;
    throw std::runtime_error(std::string(who) + " needs an actuator labelled '" + std::string(label) +
                             "' of the right kind; the agent has: " + actuatorLabels());
  }
  std::string actuatorLabels() const;

  void addSensor(std::string label, std::unique_ptr<Sensor> s);
  const std::vector<std::pair<std::string, std::unique_ptr<Sensor>>>& sensors() const { return sensors_; }
  void addActuator(std::string label, std::unique_ptr<Actuator> a);
  const std::vector<std::pair<std::string, std::unique_ptr<Actuator>>>& actuators() const { return actuators_; }
  Controller* controller() const { return controller_.get(); }
  Avoidance* avoidance() const { return avoidance_.get(); }
  void setController(std::unique_ptr<Controller> c);
  void setAvoidance(std::unique_ptr<Avoidance> a);

  std::string mode;  // what the controller says it is doing, for state and traces
  // What its motion actuators asked of physics in the last act phase (world
  // frame), for pictures; zero for an agent standing still.
  core::Vec2 commandedVelocity() const { return commanded_; }

 private:
  friend class Simulation;  // the act phase writes commanded_
  int index_;
  core::EntityId body_;
  int group_;
  core::Vec2 commanded_;
  std::vector<std::pair<std::string, std::unique_ptr<Sensor>>> sensors_;
  std::vector<std::pair<std::string, std::unique_ptr<Actuator>>> actuators_;
  // Those the sense and act phases run, in order (set once all are bound).
  std::vector<Sensor*> sensing_;
  std::vector<Actuator*> acting_;
  std::unique_ptr<Controller> controller_;
  std::unique_ptr<Avoidance> avoidance_;
};

}  // namespace ves::plugin
