#include "report_categories.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <set>

#include "commands.h"
#include "database.h"
#include "python_interpreter.h"
#include "report_compare.h"
#include "report_folder.h"
#include "report_labels.h"
#include "report_table.h"
#include "ves/open/document_error.h"

namespace ves::cli {
namespace {
using results::asDouble;
using results::asText;
using results::Value;

struct Axes {
  std::string id, name, document, names, numbers;  // names/numbers: the two axis paths
  bool namesFirst = true;
};

bool numeric(const Value& v) { return std::holds_alternative<std::int64_t>(v) || std::holds_alternative<double>(v); }

// The sweep (id, name or latest) and which of its first two axes holds names.
std::optional<Axes> axesOf(results::Database& db, const std::string& sweep) {
  auto sweeps = db.query(
      "SELECT id, name, axes, document FROM sweeps WHERE ? = '' OR id = ? OR name = ? ORDER BY submitted DESC, rowid DESC",
      {sweep, sweep, sweep});
  if (sweeps.empty()) return std::nullopt;
  Axes a;
  a.id = asText(sweeps[0][0]);
  a.name = asText(sweeps[0][1]);
  a.document = asText(sweeps[0][3]);
  const std::string axes = asText(sweeps[0][2]);
  const auto comma = axes.find(',');
  if (comma == std::string::npos) return std::nullopt;
  const std::string first = axes.substr(0, comma), rest = axes.substr(comma + 1);
  const std::string second = rest.substr(0, rest.find(','));
  auto anyText = [&](const std::string& path) {
    auto r = db.query("SELECT " + results::quoteIdentifier(path) + " FROM runs WHERE sweep_id = ? LIMIT 1", {a.id});
    return !r.empty() && !numeric(r[0][0]);
  };
  const bool t1 = anyText(first), t2 = anyText(second);
  if (t1 == t2) return std::nullopt;
  a.namesFirst = t1;
  a.names = t1 ? first : second;
  a.numbers = t1 ? second : first;
  return a;
}

// "only 5 blocks are left ... (frame 21389, 18 of 24 blocks placed)" -> the
// part before the numbers that differ from run to run.
std::string reasonKind(const std::string& reason) {
  std::string r = reason.substr(0, reason.find(" (frame"));
  if (r.starts_with("frame limit")) return "frame limit reached";
  if (r.find("separation rule broken") != std::string::npos) return "separation rule broken";
  if (r.starts_with("only ") && r.find("blocks are left") != std::string::npos) return "too few blocks left (some on failed agents)";
  if (r.starts_with("all ") && r.ends_with("agents have failed")) return "every agent failed";
  return r;
}
}  // namespace

bool hasCategoryAxis(const std::string& dbPath, const std::string& sweep) {
  try {
    results::Database db(dbPath, results::Database::Mode::readOnly);
    return axesOf(db, sweep).has_value();
  } catch (const std::exception&) {
    return false;  // the ordinary report names what is wrong with the file
  }
}

namespace {

struct Cell {
  std::int64_t runs = 0, completed = 0;  // completed: runs with a value, when a measure is asked for
  double mean = 0, sd = 0;
};

// Per (name, number): runs and the mean and deviation of frames to completion
// over completed runs, or of the measure over runs with a value; the names in
// the order the sweep lists them (its first run of each).
struct CategoryCells {
  std::vector<std::string> names;
  std::set<double> values;
  std::map<std::pair<std::string, double>, Cell> cells;
  std::map<std::pair<std::string, std::string>, std::int64_t> why;  // (name, reason) -> runs that did not complete
};

CategoryCells loadCategoryCells(results::Database& db, const Axes& axes, const MetricChoice& metric) {
  const std::string n = results::quoteIdentifier(axes.names), v = results::quoteIdentifier(axes.numbers);
  const auto rows = metric.name.empty()
                        ? db.query("SELECT " + n + ", " + v +
                                       ", COUNT(*), SUM(completed), AVG(CASE WHEN completed=1 THEN frames END),"
                                       " SUM(CASE WHEN completed=1 THEN frames*1.0*frames END), MIN(run)"
                                       " FROM runs WHERE sweep_id = ? GROUP BY 1, 2 ORDER BY 7",
                                   {axes.id})
                        : db.query("SELECT " + n + ", " + v +
                                       ", COUNT(*), COUNT(m.value), AVG(m.value), SUM(m.value*m.value), MIN(runs.run)"
                                       " FROM runs LEFT JOIN metrics m ON m.sweep_id = runs.sweep_id AND m.run = runs.run"
                                       " AND m.grp = ? AND m.name = ? WHERE runs.sweep_id = ? GROUP BY 1, 2 ORDER BY 7",
                                   {metric.group, metric.name, axes.id});
  CategoryCells out;
  for (const auto& r : rows) {
    const std::string name = asText(r[0]);
    if (std::find(out.names.begin(), out.names.end(), name) == out.names.end()) out.names.push_back(name);
    const double x = asDouble(r[1]);
    out.values.insert(x);
    Cell c{std::get<std::int64_t>(r[2]), std::get<std::int64_t>(r[3])};
    if (c.completed > 0) {
      c.mean = asDouble(r[4]);
      const double k = static_cast<double>(c.completed);
      c.sd = c.completed > 1 ? std::sqrt(std::max(0.0, (asDouble(r[5]) - k * c.mean * c.mean) / (k - 1))) : 0;
    }
    out.cells[{name, x}] = c;
  }
  if (metric.name.empty())
    for (const auto& r : db.query("SELECT " + n + ", reason FROM runs WHERE sweep_id = ? AND completed = 0", {axes.id}))
      ++out.why[{asText(r[0]), reasonKind(asText(r[1]))}];
  return out;
}

void writeCategoryCsv(const std::filesystem::path& file, const Axes& axes, const CategoryCells& t, const std::string& metric) {
  std::ofstream csv(file);
  const std::string column = metric.empty() ? "frames" : metric;
  csv << axes.names << ',' << axes.numbers << ",runs," << (metric.empty() ? "completed,completed_share" : "with_value,with_value_share")
      << ",mean_" << column << ",sd_" << column << "\n";
  for (const std::string& name : t.names)
    for (double x : t.values) {
      auto it = t.cells.find({name, x});
      if (it == t.cells.end()) continue;
      const Cell& c = it->second;
      csv << name << ',' << reportNumber(x, 12) << ',' << c.runs << ',' << c.completed << ','
          << reportNumber(static_cast<double>(c.completed) / static_cast<double>(c.runs), 6) << ','
          << (c.completed ? reportNumber(c.mean, 10) : "") << ',' << (c.completed ? reportNumber(c.sd, 10) : "") << '\n';
    }
}

void writeCategoryMarkdown(const std::filesystem::path& file, const Axes& axes, const CategoryCells& t, const std::string& measure,
                           bool byMetric) {
  std::vector<double> means;
  for (const auto& [key, c] : t.cells)
    if (c.completed) means.push_back(c.mean);
  const int places = decimalsFor(means);
  std::ofstream md(file);
  md << "# " << axes.name << ": mean " << measure << " (standard deviation)\n\n"
     << "Rows: " << axes.names << "; columns: " << axes.numbers
     << (byMetric ? ". Runs with a value only; a cell where some runs have none shows how many have one, e.g. [4/5].\n\n"
                  : ". Completed runs only; a cell with incomplete runs shows how many completed, e.g. [4/5].\n\n");
  md << "| " << axes.names << " |";
  for (double x : t.values) md << ' ' << reportNumber(x) << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < t.values.size(); ++i) md << "---|";
  md << '\n';
  for (const std::string& name : t.names) {
    md << "| " << name << " |";
    for (double x : t.values) {
      auto it = t.cells.find({name, x});
      std::string text = "-";
      if (it != t.cells.end() && it->second.completed) {
        const Cell& c = it->second;
        text = fixedNumber(c.mean, places) + " (" + fixedNumber(c.sd, places) + ")";
        if (c.completed < c.runs) text += " [" + std::to_string(c.completed) + '/' + std::to_string(c.runs) + ']';
      } else if (it != t.cells.end()) {
        text = "[0/" + std::to_string(it->second.runs) + "]";
      }
      md << ' ' << text << " |";
    }
    md << '\n';
  }
  if (!t.why.empty()) {
    md << "\n## Why runs did not complete\n\n| " << axes.names << " | reason | runs |\n|---|---|---|\n";
    for (const auto& [key, count] : t.why) md << "| " << key.first << " | " << key.second << " | " << count << " |\n";
  }
}

}  // namespace

int categoryReport(const CategoryReportArgs& a, CliContext& ctx) {
  ReportFolder::check(a.out);
  results::Database db(a.db, results::Database::Mode::readOnly);
  const std::optional<Axes> axes = axesOf(db, a.sweep);
  if (!axes) throw open::DocumentError(a.db, "the sweep has no axis of names beside an axis of numbers");
  const MetricChoice& metric = a.metric;
  std::string measure = "frames to completion";
  if (!metric.name.empty()) {
    requireMetric(metric.name, axes->name, recordedMetrics(db, axes->id));
    const auto u = db.query("SELECT unit FROM metrics WHERE sweep_id = ? AND name = ? LIMIT 1", {axes->id, metric.name});
    measure = measureWords(metric.name, u.empty() ? "" : asText(u[0][0]), metric.group);
  }
  const CategoryCells table = loadCategoryCells(db, *axes, metric);
  if (table.cells.empty()) throw open::DocumentError(a.db, "sweep " + axes->name + " has no runs yet");

  const ReportFolder folder(a.out, "report");
  const std::filesystem::path& tmp = folder.staging();
  writeCategoryCsv(tmp / "table.csv", *axes, table, metric.name);
  writeCategoryMarkdown(tmp / "table.md", *axes, table, measure, !metric.name.empty());
  folder.moveOut();
  std::string written = "table.csv table.md";
  if (a.plots) {
    const ReportLabels labels = reportLabels(axes->numbers, axes->names, axes->document, ctx.reader(), ctx.registry());
    std::filesystem::copy_file(std::filesystem::path(a.out) / "table.csv", tmp / "table.csv");
    const std::vector<std::string> plotArgs = metric.name.empty() ? std::vector<std::string>{labels.x, labels.y, labels.time}
                                                                   : std::vector<std::string>{labels.x, labels.y, measure, "measure"};
    if (const int rc = runAnalysisScript("categories.py", tmp, plotArgs); rc != 0)
      throw std::runtime_error("the plotting script categories.py failed (" + pythonInterpreter() + ", exit " + std::to_string(rc) +
                               "; its error is above), so there are no plots; the tables are written");
    std::filesystem::remove(tmp / "table.csv");
    if (std::filesystem::exists(tmp / "lines.png")) written += " lines.png";
    folder.moveOut();
  }
  std::cout << "report of " << axes->name << " (" << axes->id << "): " << table.cells.size() << " cells from " << a.db << " in "
            << a.out << ": " << written << "\n";
  return kOk;
}

}  // namespace ves::cli
