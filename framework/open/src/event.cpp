#include "ves/open/event.h"

#include "ves/open/element.h"
#include "ves/open/xml_writer.h"

namespace ves::open {

std::string eventXml(const std::string& kind, std::uint64_t frame,
                     const std::vector<std::pair<std::string, std::string>>& attributes) {
  Element e;
  e.name = "event";
  e.setAttribute("kind", kind);
  e.setAttribute("frame", std::to_string(frame));
  for (const auto& [k, v] : attributes) e.setAttribute(k, v);
  return toXml(e);
}

}  // namespace ves::open
