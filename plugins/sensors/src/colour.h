#pragma once
#include <string>

#include "ves/core/entity.h"

namespace ves::plugins::sensors {

// "white", "dark-grey", "red", "grey" or "r,g,b" with components in [0, 1].
// Throws std::invalid_argument naming the text.
core::Colour parseColour(const std::string& text);

}  // namespace ves::plugins::sensors
