#pragma once
// Text <-> typed values for attributes. Throwing versions name what was wrong
// so callers can add where it was.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace ves::open {

std::optional<double> toDouble(std::string_view s);  // finite values only
std::optional<std::int64_t> toInteger(std::string_view s);
std::optional<bool> toBoolean(std::string_view s);  // true/false/1/0

}  // namespace ves::open
