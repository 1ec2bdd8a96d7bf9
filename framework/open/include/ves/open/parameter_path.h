#pragma once
// Parameter paths address one attribute of a document the way users read the
// XML: element names joined by dots below the root, an element's label in
// brackets where siblings share a name, the attribute last.
//   agents.count                    -> <agents count=...>
//   agents.sensor[block].range      -> <agents><sensor label="block" range=...>
//   agents[wanderers].count         -> <agents name="wanderers" count=...>
#include <string>
#include <string_view>
#include <vector>

#include "ves/open/element.h"

namespace ves::open {

struct PathStep {
  std::string element;
  std::string label;  // empty when not given
};

struct ParameterPath {
  std::vector<PathStep> elements;  // below the root
  std::string attribute;
  std::string text;  // the path as written

  static ParameterPath parse(std::string_view text);  // throws DocumentError
};

// What a [bracket] matches: an element's label, else its name (groups).
std::string identity(const Element& e);

// The element the path names below root, or nullptr.
Element* findElement(Element& root, const ParameterPath& path);
const Element* findElement(const Element& root, const ParameterPath& path);

// Parses "PATH=VALUE"; throws DocumentError naming the argument.
std::pair<ParameterPath, std::string> parseAssignment(std::string_view text);

}  // namespace ves::open
