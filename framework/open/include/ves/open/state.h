#pragma once
// <state>: a consistent snapshot of a running world, as servers answer it.
#include <cstdint>
#include <string>
#include <vector>

#include "ves/open/element.h"

namespace ves::open {

struct AgentState {
  int index = 0;
  double x = 0, y = 0;
  std::string mode;
  bool holding = false;
  int blocksPlaced = 0;
  bool operator==(const AgentState&) const = default;
};

struct State {
  std::string scenario;
  std::uint64_t frame = 0;
  bool running = false;
  bool completed = false;
  int blocksPlaced = 0;
  int blocksTotal = 0;
  std::vector<AgentState> agents;

  static State fromElement(const Element& root);
  Element toElement() const;
  bool operator==(const State&) const = default;
};

}  // namespace ves::open
