#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "ves/open/document_reader.h"
#include "ves/open/scenario.h"

namespace ves::open {

// Reads and validates a scenario, applies PATH=VALUE assignments in order
// (each re-validated against the schema, errors naming the assignment), and
// returns the value object. Throws DocumentError.
Scenario loadScenario(const DocumentReader& reader, const std::filesystem::path& file,
                      const std::vector<std::string>& assignments = {});

// Applies one assignment to a validated tree; re-validates; throws DocumentError.
void applyAssignment(const DocumentReader& reader, Element& root, const std::string& assignment);

}  // namespace ves::open
