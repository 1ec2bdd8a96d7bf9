#pragma once
// <state>: a consistent snapshot of a running world, as servers answer it:
// its frame, its groups, the current values of its declared measures, and
// where each agent is and what it is doing.
#include <cstdint>
#include <string>
#include <vector>

#include "ves/open/element.h"
#include "ves/open/result.h"

namespace ves::open {

struct AgentState {
  int index = 0;
  int group = 0;  // position in State::groups
  double x = 0, y = 0;
  std::string mode;
  bool operator==(const AgentState&) const = default;
};

struct State {
  std::string scenario;
  std::uint64_t frame = 0;
  bool running = false;
  bool completed = false;
  std::string progress;  // how far the run has got, in its world's words ("12 of 24 blocks placed")
  std::vector<GroupResult> groups;
  std::vector<MetricResult> metrics;  // the world's first
  std::vector<AgentState> agents;

  const MetricResult* metric(std::string_view name) const;
  static State fromElement(const Element& root);
  Element toElement() const;
  bool operator==(const State&) const = default;
};

}  // namespace ves::open
