#pragma once
// "Did you mean": the known name nearest to a misspelt one, by edit distance.
// Names are capped at 32 characters: this runs on user input.
#include <cstddef>
#include <span>
#include <string>
#include <string_view>

namespace ves::open {

std::size_t editDistance(std::string_view a, std::string_view b);

// The name in `names` at most `most` edits from `given` (the nearest; the
// first of equals), or "" when none is that near.
std::string nearestName(std::string_view given, std::span<const std::string> names, std::size_t most);

}  // namespace ves::open
