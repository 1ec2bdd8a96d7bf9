#include "ves/plugin/agent.h"

#include "ves/plugin/avoidance.h"
#include "ves/plugin/controller.h"

namespace ves::plugin {

Agent::Agent(int index, core::EntityId body, int group) : index_(index), body_(body), group_(group) {}
Agent::~Agent() = default;
Agent::Agent(Agent&&) noexcept = default;
Agent& Agent::operator=(Agent&&) noexcept = default;

std::string Agent::sensorLabels() const {
  std::string s;
  for (const auto& [l, _] : sensors_) s += (s.empty() ? "" : ", ") + l;
  return s.empty() ? "no sensors" : s;
}

std::string Agent::actuatorLabels() const {
  std::string s;
  for (const auto& [l, _] : actuators_) s += (s.empty() ? "" : ", ") + l;
  return s.empty() ? "no actuators" : s;
}

void Agent::addActuator(std::string label, std::unique_ptr<Actuator> a) { actuators_.emplace_back(std::move(label), std::move(a)); }
void Agent::addSensor(std::string label, std::unique_ptr<Sensor> s) { sensors_.emplace_back(std::move(label), std::move(s)); }
void Agent::setController(std::unique_ptr<Controller> c) { controller_ = std::move(c); }
void Agent::setAvoidance(std::unique_ptr<Avoidance> a) { avoidance_ = std::move(a); }

}  // namespace ves::plugin
