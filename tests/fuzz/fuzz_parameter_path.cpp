// The --set path parser (agents.sensor[block].range) and PATH=VALUE splitting.
#include "fuzz_support.h"
#include "ves/open/parameter_path.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ves;
  try {
    const open::ParameterPath p = open::ParameterPath::parse(fuzz::text(data, size));
    fuzz::require(!p.attribute.empty() && !p.elements.empty());
  } catch (const open::DocumentError&) {
  }
  try {
    (void)open::parseAssignment(fuzz::text(data, size));
  } catch (const open::DocumentError&) {
  }
  return 0;
}
