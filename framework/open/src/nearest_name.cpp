#include "ves/open/nearest_name.h"

#include <algorithm>
#include <vector>

namespace ves::open {

std::size_t editDistance(std::string_view a, std::string_view b) {
  a = a.substr(0, 32);
  b = b.substr(0, 32);
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string nearestName(std::string_view given, std::span<const std::string> names, std::size_t most) {
  std::string best;
  std::size_t bestDistance = most + 1;
  for (const std::string& n : names)
    if (const std::size_t d = editDistance(given, n); d < bestDistance) bestDistance = d, best = n;
  return best;
}

}  // namespace ves::open
