#include <charconv>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "construction_spec.h"
#include "ves/open/document_error.h"
#include "ves/open/install_layout.h"

namespace ves::plugins::construction {
namespace vc = ves::construction;

namespace {
// Any path a scenario names: only a regular file of sensible size is read
// (not a folder, a FIFO that would block, or /dev/zero that never ends).
std::vector<std::string> readShapeFile(const std::filesystem::path& p) {
  constexpr std::uintmax_t kMaxShapeBytes = 1 << 20;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec)) throw std::invalid_argument("'" + p.string() + "' is not a file");
  if (std::filesystem::file_size(p, ec) > kMaxShapeBytes)
    throw std::invalid_argument("'" + p.string() + "' is over " + std::to_string(kMaxShapeBytes) + " bytes");
  std::ifstream in(p);
  std::vector<std::string> rows;
  std::string line;
  while (std::getline(in, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (line.empty() || line[0] == ';') continue;  // ';' starts a comment line
    rows.push_back(line);
  }
  return rows;
}
}  // namespace

vc::Shape loadShape(const ShapeSpec& spec, const std::filesystem::path& scenarioDirectory) {
  const open::Origin& at = spec.origin;
  auto fail = [&](const std::string& why) { return open::DocumentError(at.source, at.line, at.column, why); };
  std::vector<std::string> rows = spec.rows;
  if (!spec.file.empty()) {
    if (!rows.empty()) throw fail("<shape> takes either a file or rows, not both");
    std::filesystem::path f = scenarioDirectory / spec.file;
    if (!std::filesystem::exists(f)) f = open::shareDir() / "shapes" / spec.file;
    if (!std::filesystem::exists(f))
      throw fail("shape file '" + spec.file + "' not found next to the scenario or in share/ves/shapes");
    try {
      rows = readShapeFile(f);
    } catch (const std::invalid_argument& e) {
      throw fail(std::string("shape file ") + e.what());
    }
  }
  std::optional<std::pair<int, int>> seed;
  if (!spec.seed.empty()) {
    // The schema allows only "digits,digits"; the numbers may still be too long.
    const std::string& t = spec.seed;
    const auto comma = t.find(',');
    int c = 0, r = 0;
    const auto a = std::from_chars(t.data(), t.data() + comma, c);
    const auto b = std::from_chars(t.data() + comma + 1, t.data() + t.size(), r);
    if (a.ec != std::errc() || b.ec != std::errc() || c > 100000 || r > 100000)
      throw fail("seed '" + t + "' is out of range (column and row at most 100000)");
    seed = {c, r};
  }
  try {
    return vc::Shape::fromRows(rows, seed);
  } catch (const std::invalid_argument& e) {
    throw fail(std::string("shape: ") + e.what());
  }
}

}  // namespace ves::plugins::construction
