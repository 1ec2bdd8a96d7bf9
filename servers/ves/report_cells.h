#pragma once
// One sweep's results as `ves report` tabulates them: per point of its first
// two axes, runs, runs with a value, mean and standard deviation of one
// measure the sweep's world declared (by default its first), or, for a
// database of a VES before measures were recorded, of frames to completion.
#include <cstdint>
#include <string>
#include <vector>

namespace ves::results {
class Database;
}

namespace ves::cli {

struct ReportCell {
  double x = 0, y = 0;
  std::int64_t runs = 0, completed = 0;  // completed: runs with a value
  double mean = 0, sd = 0;  // over runs with a value
};

struct MetricChoice {
  std::string name;   // empty: the world's first
  std::string group;  // empty: the run's value
};

struct SweepCells {
  std::string id, name, xName, yName;  // yName empty for a one-axis sweep
  std::string document;                // the <sweep> as submitted (empty in hand-made databases)
  std::vector<ReportCell> cells;       // ordered by x, then y
  std::string metric, unit;            // the measure tabulated; empty: frames to completion (an old database)
  std::string group;
};

// Reads sweep `sweep` (id or name; empty: the latest) of database `db`.
// Throws open::DocumentError naming the file for anything that is not a VES
// results database with that sweep and some runs.
// A measure that is not the sweep's, or a group it has not, is refused naming
// what it has.
SweepCells loadSweepCells(const std::string& db, const std::string& sweep, const MetricChoice& metric = {});

// The measures recorded for a sweep, in its world's order (none in a database
// made before measures were recorded).
std::vector<std::string> recordedMetrics(results::Database& db, const std::string& sweepId);
// Refuses `--metric name` in one line, naming what the sweep has, unless `known` holds it.
void requireMetric(const std::string& name, const std::string& sweepName, const std::vector<std::string>& known);
// A measure in words: "food collected (items)", "blocks placed (blocks), group builders".
std::string measureWords(std::string name, const std::string& unit, const std::string& group);

}  // namespace ves::cli
