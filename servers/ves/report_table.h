#pragma once
// The Markdown grid both `ves report` tables are: one row per value of the
// first axis, one column per value of the second.
#include <functional>
#include <optional>
#include <ostream>
#include <set>
#include <string>

namespace ves::cli {

std::string reportNumber(double v, int digits = 6);  // %g with that many digits

// cell(x, y): the cell's text, or nullopt for "-". yName empty: one column, titled `column`.
void writeMarkdownGrid(std::ostream& md, const std::string& xName, const std::string& yName, const std::set<double>& xs,
                       const std::set<double>& ys, const std::function<std::optional<std::string>(double, double)>& cell,
                       const std::string& column = "frames");

}  // namespace ves::cli
