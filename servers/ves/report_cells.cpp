#include "report_cells.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "database.h"
#include "database_check.h"
#include "ves/open/document_error.h"

namespace ves::cli {
using results::asDouble;
using results::asText;

namespace {

std::string listOf(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

}  // namespace

std::vector<std::string> recordedMetrics(results::Database& db, const std::string& sweepId) {
  std::vector<std::string> names;
  if (db.query("SELECT name FROM sqlite_master WHERE type='table' AND name='metrics'").empty()) return names;
  for (const auto& r : db.query("SELECT name FROM metrics WHERE sweep_id = ? GROUP BY name ORDER BY MIN(position)", {sweepId}))
    names.push_back(asText(r[0]));
  return names;
}

void requireMetric(const std::string& name, const std::string& sweepName, const std::vector<std::string>& known) {
  if (std::find(known.begin(), known.end(), name) == known.end())
    throw open::DocumentError("--metric " + name, "sweep " + sweepName + " has no measure '" + name + "'; it has: " + listOf(known));
}

std::string measureWords(std::string name, const std::string& unit, const std::string& group) {
  std::replace(name.begin(), name.end(), '_', ' ');
  return name + (unit.empty() ? "" : " (" + unit + ")") + (group.empty() ? "" : ", group " + group);
}

SweepCells loadSweepCells(const std::string& dbPath, const std::string& sweep, const MetricChoice& choice) {
  // Missing, not VES's, or damaged (SQLite's integrity check): named as such
  // instead of surfacing SQLite's words.
  results::checkResultsDatabase("", dbPath, results::DatabaseUse::read);
  results::Database db(dbPath, results::Database::Mode::readOnly);
  // Which sweep: the one asked for (id or name), else the latest submitted.
  auto sweeps = db.query(
      "SELECT id, name, axes, runs, document FROM sweeps WHERE ? = '' OR id = ? OR name = ? ORDER BY submitted DESC, rowid DESC",
      {sweep, sweep, sweep});
  if (sweeps.empty())
    throw open::DocumentError(dbPath, sweep.empty() ? "the database holds no sweep" : "no sweep " + sweep + " in it");
  const std::string id = asText(sweeps[0][0]), name = asText(sweeps[0][1]), axesText = asText(sweeps[0][2]);
  std::vector<std::string> axes;
  for (std::size_t at = 0; !axesText.empty() && at <= axesText.size();) {
    std::size_t comma = axesText.find(',', at);
    if (comma == std::string::npos) comma = axesText.size();
    axes.push_back(axesText.substr(at, comma - at));
    at = comma + 1;
  }
  if (axes.empty()) throw open::DocumentError(dbPath, "sweep " + name + " has no axes to tabulate");
  const std::string x = results::quoteIdentifier(axes[0]);
  const std::string y = axes.size() > 1 ? results::quoteIdentifier(axes[1]) : "0";
  // Which measure: the one asked for, else the world's first; a database of
  // a VES before measures has only frames to completion.
  const bool measured = !db.query("SELECT name FROM sqlite_master WHERE type='table' AND name='metrics'").empty();
  std::vector<std::string> metrics = recordedMetrics(db, id), groups;
  if (measured)
    for (const auto& r : db.query("SELECT DISTINCT grp FROM metrics WHERE sweep_id = ? AND grp != '' ORDER BY grp", {id}))
      groups.push_back(asText(r[0]));
  SweepCells out;
  if (!choice.name.empty() && metrics.empty())
    throw open::DocumentError("--metric " + choice.name, "sweep " + name + " in " + dbPath +
                                                             " has no measures recorded (made by a VES before measures); "
                                                             "leave out --metric for its frames to completion");
  if (!choice.name.empty()) requireMetric(choice.name, name, metrics);
  if (!choice.group.empty() && std::find(groups.begin(), groups.end(), choice.group) == groups.end())
    throw open::DocumentError("--group " + choice.group, "sweep " + name + " has no group '" + choice.group + "' with values of its own; it has: " + listOf(groups));
  // A sweep begun by a VES before measures and resumed by this one has them
  // for its later runs only: by default it is tabulated as before, from frames.
  bool everyRunMeasured = !metrics.empty();
  if (everyRunMeasured && choice.name.empty()) {
    const auto counts = db.query("SELECT (SELECT COUNT(*) FROM runs WHERE sweep_id = ? AND failure IS NULL),"
                                 " (SELECT COUNT(DISTINCT run) FROM metrics WHERE sweep_id = ?)",
                                 {id, id});
    everyRunMeasured = std::get<std::int64_t>(counts[0][0]) <= std::get<std::int64_t>(counts[0][1]);
  }
  std::vector<std::vector<results::Value>> rows;
  if (!choice.name.empty() || everyRunMeasured) {
    out.metric = choice.name.empty() ? metrics.front() : choice.name;
    out.group = choice.group;
    const auto unit = db.query("SELECT unit FROM metrics WHERE sweep_id = ? AND name = ? LIMIT 1", {id, out.metric});
    out.unit = unit.empty() ? "" : asText(unit[0][0]);
    // Mean and standard deviation over the runs with a value (a time to
    // completion has none for a run that did not complete).
    rows = db.query("SELECT " + x + ", " + y +
                        ", COUNT(*), COUNT(m.value), AVG(m.value), SUM(m.value*m.value), COUNT(m.value)"
                        " FROM runs LEFT JOIN metrics m ON m.sweep_id = runs.sweep_id AND m.run = runs.run"
                        " AND m.grp = ? AND m.name = ? WHERE runs.sweep_id = ? GROUP BY 1, 2 ORDER BY 1, 2",
                    {out.group, out.metric, id});
  } else {
    // Mean and standard deviation over completed runs; runs that hit the frame
    // limit or failed are counted but not averaged.
    rows = db.query("SELECT " + x + ", " + y +
                        ", COUNT(*), SUM(completed), AVG(CASE WHEN completed=1 THEN frames END),"
                        " SUM(CASE WHEN completed=1 THEN frames*1.0*frames END),"
                        " SUM(CASE WHEN completed=1 THEN 1 ELSE 0 END)"
                        " FROM runs WHERE sweep_id = ? GROUP BY 1, 2 ORDER BY 1, 2",
                    {id});
  }
  if (rows.empty()) throw open::DocumentError(dbPath, "sweep " + name + " has no runs yet");
  out.id = id;
  out.name = name;
  out.xName = axes[0];
  out.yName = axes.size() > 1 ? axes[1] : "";
  out.document = asText(sweeps[0][4]);
  for (const auto& r : rows) {
    ReportCell c{asDouble(r[0]), asDouble(r[1]), std::get<std::int64_t>(r[2]), std::get<std::int64_t>(r[6]), 0, 0};
    if (c.completed > 0) {
      c.mean = asDouble(r[4]);
      const double n = static_cast<double>(c.completed);
      c.sd = c.completed > 1 ? std::sqrt(std::max(0.0, (asDouble(r[5]) - n * c.mean * c.mean) / (n - 1))) : 0;
    }
    out.cells.push_back(c);
  }

  return out;
}

}  // namespace ves::cli
