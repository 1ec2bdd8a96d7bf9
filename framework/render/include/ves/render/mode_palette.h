#pragma once
// The colour an agent is drawn in for what it is doing (Agent::mode, the
// modes --trace records): fixed colours for the builder's modes, and a stable
// colour from a small palette for any other plugin's.
#include <string_view>

#include "ves/core/entity.h"

namespace ves::render {

core::Colour modeColour(std::string_view mode);

}  // namespace ves::render
