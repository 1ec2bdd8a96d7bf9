#pragma once
// `ves report` of a sweep with an axis of names (e.g. structure.plugin: the
// block kinds) against an axis of numbers (agents.count, a failure rate):
// one line per name, time to completion (or the measure asked for) and the
// share of runs that completed (that have a value), with why the others did not.
#include <string>

#include "cli_context.h"
#include "report_cells.h"

namespace ves::cli {

struct CategoryReportArgs {
  std::string db, out, sweep;
  bool plots = true;
  MetricChoice metric;  // empty name: frames to completion, as the block kinds' reports
};

// Throws open::DocumentError if the sweep's first two axes are not one of
// names and one of numbers; returns the exit code.
int categoryReport(const CategoryReportArgs& args, CliContext& ctx);

// Whether the sweep's first two axes are one of names and one of numbers.
bool hasCategoryAxis(const std::string& db, const std::string& sweep);

}  // namespace ves::cli
