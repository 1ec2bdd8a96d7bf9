#pragma once
// <event>: what servers tell listeners. A kind, the frame it happened in (0
// for events outside a world, e.g. a sweep's), and kind-specific attributes.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace ves::open {

std::string eventXml(const std::string& kind, std::uint64_t frame,
                     const std::vector<std::pair<std::string, std::string>>& attributes = {});

}  // namespace ves::open
