#pragma once
#include <string>

#include "ves/open/element.h"

namespace ves::open {

// Serialises an element tree as an XML document (UTF-8, two-space indent).
std::string toXml(const Element& root);

// Shortest text that reads back as the same double.
std::string formatDouble(double value);

}  // namespace ves::open
