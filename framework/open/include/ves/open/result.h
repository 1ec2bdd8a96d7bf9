#pragma once
// <result>: what one finished run reports: how it ended, and the values of
// the measures its world and controllers declare (the run's, each group's,
// each agent's).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ves/open/element.h"

namespace ves::open {

struct MetricResult {
  std::string name;  // lower_snake_case
  std::string unit;
  std::optional<double> value;                // the run's; none when it has none (not completed)
  std::vector<std::optional<double>> groups;  // by group (agent metrics only)
  std::vector<std::optional<double>> agents;  // by agent (agent metrics only)
  bool operator==(const MetricResult&) const = default;
};

struct GroupResult {
  std::string name;  // empty for a scenario's single unnamed group
  int agents = 0;
  bool operator==(const GroupResult&) const = default;
};

struct Result {
  std::string scenario;
  std::uint64_t seed = 0;
  std::uint64_t frames = 0;
  bool completed = false;
  std::string reason;  // empty when completed
  double wallSeconds = 0;
  int stuckAgents = 0;
  std::vector<GroupResult> groups;
  std::vector<MetricResult> metrics;  // in declaration order: the world's first

  const MetricResult* metric(std::string_view name) const;
  static Result fromElement(const Element& root);
  Element toElement() const;
  bool operator==(const Result&) const = default;
};

// "items_gathered 12, robots_idle 3": the measures that have a value, for
// one-line messages.
std::string metricsText(const std::vector<MetricResult>& metrics);

// The <group> and <metric> elements results and states share.
Element groupElement(const GroupResult& g);
GroupResult groupFrom(const Element& e);
Element metricElement(const MetricResult& m);
MetricResult metricFrom(const Element& e);

}  // namespace ves::open
