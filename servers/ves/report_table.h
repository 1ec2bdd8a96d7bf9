#pragma once
// The Markdown grid both `ves report` tables are: one row per value of the
// first axis, one column per value of the second.
#include <functional>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <vector>

namespace ves::cli {

std::string reportNumber(double v, int digits = 6);  // %g with that many digits

// Decimal places that show how values differ: one significant digit of their
// spread (of their size when all are equal), 0 to 6. Frames show whole
// numbers; a measure between 0 and 1 shows two places.
int decimalsFor(const std::vector<double>& values);
std::string fixedNumber(double v, int decimals);  // "%.*f", never "-0"

// cell(x, y): the cell's text, or nullopt for "-". yName empty: one column, titled `column`.
void writeMarkdownGrid(std::ostream& md, const std::string& xName, const std::string& yName, const std::set<double>& xs,
                       const std::set<double>& ys, const std::function<std::optional<std::string>(double, double)>& cell,
                       const std::string& column = "frames");

}  // namespace ves::cli
