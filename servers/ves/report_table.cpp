#include "report_table.h"

#include <cstdio>

namespace ves::cli {

std::string reportNumber(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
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
