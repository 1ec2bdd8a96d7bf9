// --set PATH=VALUE applied to the thesis scenario: refused with DocumentError
// or a tree that still validates and reads as a Scenario.
#include "fuzz_support.h"
#include "ves/open/scenario.h"
#include "ves/open/scenario_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ves;
  static const open::Element thesis = fuzz::reader().readFile(VES_FUZZ_SCENARIO, "scenario");
  open::Element tree = thesis;
  try {
    open::applyAssignment(fuzz::reader(), tree, std::string(fuzz::text(data, size)));
    (void)open::Scenario::fromElement(tree);
  } catch (const open::DocumentError&) {
  }
  return 0;
}
