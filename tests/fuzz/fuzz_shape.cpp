// The shape parser: the lines of a .shape file (';' comments), refused with
// std::invalid_argument or made into a Shape whose checks run to an answer.
#include <stdexcept>
#include <string>
#include <vector>

#include "fuzz_support.h"
#include "ves/construction/shape.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ves;
  std::vector<std::string> rows;
  std::string line;
  for (char c : fuzz::text(data, size)) {
    if (c != '\n') {
      line += c;
      continue;
    }
    if (!line.empty() && line[0] != ';') rows.push_back(line);
    line.clear();
  }
  if (!line.empty() && line[0] != ';') rows.push_back(line);
  try {
    const construction::Shape s = construction::Shape::fromRows(rows, std::nullopt);
    (void)s.problem();
    fuzz::require(s.contains({0, 0}));
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
