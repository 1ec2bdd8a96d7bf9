#pragma once
// One sweep's results as `ves report` tabulates them: per point of its first
// two axes, runs, completed runs, mean and standard deviation of frames.
#include <cstdint>
#include <string>
#include <vector>

namespace ves::cli {

struct ReportCell {
  double x = 0, y = 0;
  std::int64_t runs = 0, completed = 0;
  double mean = 0, sd = 0;  // over completed runs
};

struct SweepCells {
  std::string id, name, xName, yName;  // yName empty for a one-axis sweep
  std::string document;                // the <sweep> as submitted (empty in hand-made databases)
  std::vector<ReportCell> cells;       // ordered by x, then y
};

// Reads sweep `sweep` (id or name; empty: the latest) of database `db`.
// Throws open::DocumentError naming the file for anything that is not a VES
// results database with that sweep and some runs.
SweepCells loadSweepCells(const std::string& db, const std::string& sweep);

}  // namespace ves::cli
