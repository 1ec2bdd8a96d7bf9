#pragma once
// <result>: what one finished run reports.
#include <cstdint>
#include <string>
#include <vector>

#include "ves/open/element.h"

namespace ves::open {

struct Result {
  std::string scenario;
  std::uint64_t seed = 0;
  std::uint64_t frames = 0;
  bool completed = false;
  int blocksPlaced = 0;
  int blocksTotal = 0;
  std::string reason;  // empty when completed
  double wallSeconds = 0;
  int stuckAgents = 0;
  std::vector<int> blocksPerAgent;

  static Result fromElement(const Element& root);
  Element toElement() const;
  bool operator==(const Result&) const = default;
};

}  // namespace ves::open
