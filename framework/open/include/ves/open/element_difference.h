#pragma once
// The first place two documents differ, as a --set path and both values, so
// "another scenario" can say which value to give.
#include <optional>
#include <string>

#include "ves/open/element.h"

namespace ves::open {

struct ElementDifference {
  std::string path;  // e.g. "agents.sensor[block].range", "agents" (a child more or less)
  std::string left, right;  // the values ("(none)" when absent)
};

// Children are matched in order; attributes by name. Positions are ignored.
std::optional<ElementDifference> firstDifference(const Element& left, const Element& right);

}  // namespace ves::open
