#include "report_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ves::cli {

std::string reportNumber(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

int decimalsFor(const std::vector<double>& values) {
  double lo = INFINITY, hi = -INFINITY;
  for (double v : values)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (lo > hi) return 0;
  const double scale = hi > lo ? hi - lo : std::max(std::fabs(lo), std::fabs(hi));
  if (scale == 0) return 0;
  return std::clamp(1 - static_cast<int>(std::floor(std::log10(scale))), 0, 6);
}

std::string fixedNumber(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

void writeMarkdownGrid(std::ostream& md, const std::string& xName, const std::string& yName, const std::set<double>& xs,
                       const std::set<double>& ys, const std::function<std::optional<std::string>(double, double)>& cell,
                       const std::string& column) {
  md << "| " << xName << " |";
  for (double v : ys) md << ' ' << (yName.empty() ? column : reportNumber(v)) << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < ys.size(); ++i) md << "---|";
  md << '\n';
  for (double xv : xs) {
    md << "| " << reportNumber(xv) << " |";
    for (double yv : ys) {
      const std::optional<std::string> text = cell(xv, yv);
      md << ' ' << (text ? *text : "-") << " |";
    }
    md << '\n';
  }
}

}  // namespace ves::cli
