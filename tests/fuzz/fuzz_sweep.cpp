// The sweep reader: refused with DocumentError, or a sweep whose run count and
// expansion agree (bounded: the reader refuses sweeps past its limits).
#include "fuzz_support.h"
#include "ves/open/sweep.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ves;
  try {
    const open::Sweep s = open::Sweep::fromElement(fuzz::reader().readString(fuzz::text(data, size), "fuzz", "sweep"));
    if (s.runCount() <= 100000) {
      const auto runs = s.expand();
      fuzz::require(runs.size() == s.runCount());
      if (!runs.empty()) (void)s.runScenario(runs.back());
    }
    (void)s.id();
  } catch (const open::DocumentError&) {
  }
  return 0;
}
