#pragma once
// Schema messages in plain words: Xerces speaks of facets and regular
// expressions ("minInclusive facet value '1'", "does not match regular
// expression facet '[+\-]?[0-9]+'"); users need "must be at least 1".
#include <string>

namespace ves::open {

// The message with its common facet phrasings translated; others unchanged.
std::string plainSchemaMessage(const std::string& xercesMessage);

}  // namespace ves::open
