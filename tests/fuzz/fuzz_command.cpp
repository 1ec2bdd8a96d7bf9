// The <command> reader (what `ves ctl raw` sends to the conductor).
#include "fuzz_support.h"
#include "ves/open/command.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ves;
  try {
    (void)open::Command::fromElement(fuzz::reader().readString(fuzz::text(data, size), "fuzz", "command"));
  } catch (const open::DocumentError&) {
  }
  return 0;
}
