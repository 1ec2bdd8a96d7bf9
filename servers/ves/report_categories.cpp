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

int categoryReport(const CategoryReportArgs& a, CliContext& ctx) {
  ReportFolder::check(a.out);
  results::Database db(a.db, results::Database::Mode::readOnly);
  const std::optional<Axes> axes = axesOf(db, a.sweep);
  if (!axes) throw open::DocumentError(a.db, "the sweep has no axis of names beside an axis of numbers");
  const std::string n = results::quoteIdentifier(axes->names), v = results::quoteIdentifier(axes->numbers);
  const MetricChoice& metric = a.metric;
  std::string measure = "frames to completion", unit;
  if (!metric.name.empty()) {
    const bool measured = !db.query("SELECT name FROM sqlite_master WHERE type='table' AND name='metrics'").empty();
    std::vector<std::string> known;
    if (measured)
      for (const auto& r : db.query("SELECT name FROM metrics WHERE sweep_id = ? GROUP BY name ORDER BY MIN(position)", {axes->id}))
        known.push_back(asText(r[0]));
    if (std::find(known.begin(), known.end(), metric.name) == known.end()) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      throw open::DocumentError("--metric " + metric.name,
                                "sweep " + axes->name + " has no measure '" + metric.name + "'; it has: " + (list.empty() ? "none" : list));
    }
    const auto u = db.query("SELECT unit FROM metrics WHERE sweep_id = ? AND name = ? LIMIT 1", {axes->id, metric.name});
    unit = u.empty() ? "" : asText(u[0][0]);
    measure = metric.name;
    std::replace(measure.begin(), measure.end(), '_', ' ');
    if (!unit.empty()) measure += " (" + unit + ")";
    if (!metric.group.empty()) measure += ", group " + metric.group;
  }
  // Names in the order the sweep lists them (its first run of each). A measure:
  // its mean over the runs with a value; else frames over the completed runs.
  auto rows = metric.name.empty()
                  ? db.query("SELECT " + n + ", " + v +
                                 ", COUNT(*), SUM(completed), AVG(CASE WHEN completed=1 THEN frames END),"
                                 " SUM(CASE WHEN completed=1 THEN frames*1.0*frames END), MIN(run)"
                                 " FROM runs WHERE sweep_id = ? GROUP BY 1, 2 ORDER BY 7",
                             {axes->id})
                  : db.query("SELECT " + n + ", " + v +
                                 ", COUNT(*), COUNT(m.value), AVG(m.value), SUM(m.value*m.value), MIN(runs.run)"
                                 " FROM runs LEFT JOIN metrics m ON m.sweep_id = runs.sweep_id AND m.run = runs.run"
                                 " AND m.grp = ? AND m.name = ? WHERE runs.sweep_id = ? GROUP BY 1, 2 ORDER BY 7",
                             {metric.group, metric.name, axes->id});
  if (rows.empty()) throw open::DocumentError(a.db, "sweep " + axes->name + " has no runs yet");
  std::vector<std::string> names;
  std::set<double> values;
  struct Cell {
    std::int64_t runs = 0, completed = 0;
    double mean = 0, sd = 0;
  };
  std::map<std::pair<std::string, double>, Cell> cells;
  for (const auto& r : rows) {
    const std::string name = asText(r[0]);
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    const double x = asDouble(r[1]);
    values.insert(x);
    Cell c{std::get<std::int64_t>(r[2]), std::get<std::int64_t>(r[3])};
    if (c.completed > 0) {
      c.mean = asDouble(r[4]);
      const double k = static_cast<double>(c.completed);
      c.sd = c.completed > 1 ? std::sqrt(std::max(0.0, (asDouble(r[5]) - k * c.mean * c.mean) / (k - 1))) : 0;
    }
    cells[{name, x}] = c;
  }
  std::map<std::pair<std::string, std::string>, std::int64_t> why;  // (name, reason) -> runs
  if (metric.name.empty())
    for (const auto& r : db.query("SELECT " + n + ", reason FROM runs WHERE sweep_id = ? AND completed = 0", {axes->id}))
      ++why[{asText(r[0]), reasonKind(asText(r[1]))}];
  std::vector<double> means;
  for (const auto& [key, c] : cells)
    if (c.completed) means.push_back(c.mean);
  const int places = decimalsFor(means);

  const ReportFolder folder(a.out, "report");
  const std::filesystem::path& tmp = folder.staging();
  {
    std::ofstream csv(tmp / "table.csv");
    const std::string column = metric.name.empty() ? "frames" : metric.name;
    csv << axes->names << ',' << axes->numbers << ",runs," << (metric.name.empty() ? "completed,completed_share" : "with_value,with_value_share")
        << ",mean_" << column << ",sd_" << column << "\n";
    for (const std::string& name : names)
      for (double x : values) {
        auto it = cells.find({name, x});
        if (it == cells.end()) continue;
        const Cell& c = it->second;
        csv << name << ',' << reportNumber(x, 12) << ',' << c.runs << ',' << c.completed << ','
            << reportNumber(static_cast<double>(c.completed) / static_cast<double>(c.runs), 6) << ','
            << (c.completed ? reportNumber(c.mean, 10) : "") << ',' << (c.completed ? reportNumber(c.sd, 10) : "") << '\n';
      }
  }
  {
    std::ofstream md(tmp / "table.md");
    md << "# " << axes->name << ": mean " << measure << " (standard deviation)\n\n"
       << "Rows: " << axes->names << "; columns: " << axes->numbers
       << (metric.name.empty() ? ". Completed runs only; a cell with incomplete runs shows how many completed, e.g. [4/5].\n\n"
                               : ". Runs with a value only; a cell where some runs have none shows how many have one, e.g. [4/5].\n\n");
    md << "| " << axes->names << " |";
    for (double x : values) md << ' ' << reportNumber(x) << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < values.size(); ++i) md << "---|";
    md << '\n';
    for (const std::string& name : names) {
      md << "| " << name << " |";
      for (double x : values) {
        auto it = cells.find({name, x});
        std::string text = "-";
        if (it != cells.end() && it->second.completed) {
          const Cell& c = it->second;
          text = fixedNumber(c.mean, places) + " (" + fixedNumber(c.sd, places) + ")";
          if (c.completed < c.runs) text += " [" + std::to_string(c.completed) + '/' + std::to_string(c.runs) + ']';
        } else if (it != cells.end()) {
          text = "[0/" + std::to_string(it->second.runs) + "]";
        }
        md << ' ' << text << " |";
      }
      md << '\n';
    }
    if (!why.empty()) {
      md << "\n## Why runs did not complete\n\n| " << axes->names << " | reason | runs |\n|---|---|---|\n";
      for (const auto& [key, count] : why) md << "| " << key.first << " | " << key.second << " | " << count << " |\n";
    }
  }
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
  std::cout << "report of " << axes->name << " (" << axes->id << "): " << cells.size() << " cells from " << a.db << " in "
            << a.out << ": " << written << "\n";
  return kOk;
}

}  // namespace ves::cli
