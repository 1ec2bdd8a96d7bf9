// The scenario reader: any bytes either refused with DocumentError or read
// into a Scenario that writes back to a document the schema accepts and that
// reads back to the same Scenario.
#include "fuzz_support.h"
#include "ves/open/scenario.h"
#include "ves/open/xml_writer.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ves;
  try {
    const open::Scenario s = open::Scenario::fromElement(fuzz::reader().readString(fuzz::text(data, size), "fuzz", "scenario"));
    const std::string again = open::toXml(s.toElement());
    const open::Scenario t = open::Scenario::fromElement(fuzz::reader().readString(again, "again", "scenario"));
    fuzz::require(s == t);
  } catch (const open::DocumentError&) {
  }
  return 0;
}
