// The <state> reader (what clients read back), with a write/read round trip.
#include "fuzz_support.h"
#include "ves/open/state.h"
#include "ves/open/xml_writer.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ves;
  try {
    const open::State s = open::State::fromElement(fuzz::reader().readString(fuzz::text(data, size), "fuzz", "state"));
    (void)open::State::fromElement(fuzz::reader().readString(open::toXml(s.toElement()), "again", "state"));
  } catch (const open::DocumentError&) {
  }
  return 0;
}
