// ves report DB: the thesis's analysis of a sweep. Every number comes from SQL
// over the runs table (means, standard deviations, counts) and from the
// exponential fit here; the plotting script only draws the CSVs written here.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>

#include "commands.h"
#include "python_interpreter.h"
#include "database.h"
#include "report_categories.h"
#include "report_cells.h"
#include "report_compare.h"
#include "report_folder.h"
#include "report_labels.h"
#include "report_table.h"
#include "ves/open/document_error.h"
#include "ves/open/install_layout.h"

namespace ves::cli {
namespace {

namespace fs = std::filesystem;
using results::asDouble;
using results::asText;
using results::Value;

struct ReportArgs {
  std::vector<std::string> dbs;
  std::string db, out = ".", sweep, sweepB, format = "png";
  MetricChoice metric;
  bool plots = true;
};

std::string num(double v, int digits = 6) { return reportNumber(v, digits); }

}  // namespace

int runAnalysisScript(const std::string& name, const fs::path& dir, const std::vector<std::string>& args) {
  const fs::path script = open::shareDir() / "analysis" / name;
  std::vector<std::string> argv{pythonInterpreter(), script.string(), dir.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> c;
    for (std::string& s : argv) c.push_back(s.data());
    c.push_back(nullptr);
    execvp(c[0], c.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

namespace {

// table.csv (every cell, full precision) and table.md (the grid, digits by the values' spread).
void writeTables(const fs::path& tmp, const SweepCells& loaded, const std::string& measure, const std::string& column) {
  const std::vector<ReportCell>& cells = loaded.cells;
  const std::string &xName = loaded.xName, &yName = loaded.yName, &name = loaded.name;
  std::ofstream csv(tmp / "table.csv");
  csv << xName << ',' << (yName.empty() ? "(none)" : yName) << ",runs," << (loaded.metric.empty() ? "completed" : "with_value")
      << ",mean_" << column << ",sd_" << column << '\n';
  for (const ReportCell& c : cells)
    csv << num(c.x, 12) << ',' << num(c.y, 12) << ',' << c.runs << ',' << c.completed << ','
        << (c.completed ? num(c.mean, 10) : "") << ',' << (c.completed ? num(c.sd, 10) : "") << '\n';
  std::set<double> xs, ys;
  for (const ReportCell& c : cells) {
    xs.insert(c.x);
    ys.insert(c.y);
  }
  std::map<std::pair<double, double>, const ReportCell*> at;
  for (const ReportCell& c : cells) at[{c.x, c.y}] = &c;
  std::ofstream md(tmp / "table.md");
  md << "# " << name << ": mean " << measure << " (standard deviation)\n\n"
     << "Rows: " << xName << (yName.empty() ? "" : "; columns: " + yName) << ". "
     << (loaded.metric.empty() ? "Completed runs only; a cell with incomplete runs shows how many completed, e.g. [4/5].\n\n"
                               : "Runs with a value only; a cell where some runs have none shows how many have one, e.g. [4/5].\n\n");
  std::vector<double> means;
  for (const ReportCell& c : cells)
    if (c.completed) means.push_back(c.mean);
  const int places = decimalsFor(means);  // whole frames; 0.23 for a measure between 0 and 1
  writeMarkdownGrid(md, xName, yName, xs, ys, [&](double xv, double yv) -> std::optional<std::string> {
    auto it = at.find({xv, yv});
    if (it == at.end() || !it->second->completed) return std::nullopt;
    const ReportCell& c = *it->second;
    std::string text = fixedNumber(c.mean, places) + " (" + fixedNumber(c.sd, places) + ")";
    if (c.completed < c.runs) text += " [" + std::to_string(c.completed) + '/' + std::to_string(c.runs) + ']';
    return text;
  }, column);
}

int report(const ReportArgs& a, CliContext& ctx) {
  ReportFolder::check(a.out);
  if (!a.metric.group.empty() && a.metric.name.empty()) throw open::DocumentError("--group", "needs --metric: which measure of the group");
  if (hasCategoryAxis(a.db, a.sweep)) return categoryReport({a.db, a.out, a.sweep, a.plots, a.metric}, ctx);
  const SweepCells loaded = loadSweepCells(a.db, a.sweep, a.metric);
  const std::string measure = loaded.metric.empty() ? "frames to completion" : measureWords(loaded.metric, loaded.unit, loaded.group);
  const std::string column = loaded.metric.empty() ? "frames" : loaded.metric;
  const std::vector<ReportCell>& cells = loaded.cells;
  const std::string &id = loaded.id, &name = loaded.name;
  // Written into a staging folder, then moved into --out: the tables first, so
  // a plotting failure loses only the plots.
  const ReportFolder folder(a.out, "report");
  const fs::path& tmp = folder.staging();
  auto moveOut = [&] { folder.moveOut(); };
  const std::string &xName = loaded.xName, &yName = loaded.yName;
  writeTables(tmp, loaded, measure, column);
  moveOut();
  std::string written = "table.csv table.md";
  auto listing = [&] { return "report of " + name + " (" + id + "): " + std::to_string(cells.size()) + " cells from " + a.db + " in " + a.out + ": "; };
  // The fits of T(N) = A + T1 exp(-K N) are scipy's (fits.py); one that fails
  // or finds too few values leaves the tables.
  fs::copy_file(fs::path(a.out) / "table.csv", tmp / "table.csv");
  if (const int rc = runAnalysisScript("fits.py", tmp, {}); rc != 0) {
    std::cout << listing() << written << "\n";
    throw std::runtime_error("the fitting script fits.py failed (" + pythonInterpreter() + ", exit " + std::to_string(rc) +
                             "; its error is above), so there are no fits or plots; the tables are written");
  }
  const bool fitted = fs::exists(tmp / "fits.csv");
  if (fitted) {
    fs::copy_file(tmp / "fits.csv", fs::path(a.out) / "fits.csv", fs::copy_options::overwrite_existing);  // replaces an earlier report's
    written += " fits.csv";
  }
  if (a.plots) {
    const ReportLabels labels = reportLabels(xName, yName, loaded.document, ctx.reader(), ctx.registry());
    // A measure in frames says how long one is.
    std::string valueLabel = loaded.metric.empty() ? labels.time : measure;
    if (!loaded.metric.empty() && loaded.unit == "frames")
      valueLabel.replace(valueLabel.find("(frames)"), 8, "(frames; " + labels.frames + ")");
    if (const int rc = runAnalysisScript("plots.py", tmp, {labels.x, labels.y, valueLabel, a.format}); rc != 0) {
      std::cout << listing() << written << "\n";
      throw std::runtime_error("the plotting script plots.py failed (" + pythonInterpreter() + ", exit " + std::to_string(rc) +
                               "; its error is above), so there are no plots; the tables are written");
    }
  }
  fs::remove(tmp / "table.csv");
  fs::remove(tmp / "fits.csv");
  for (const char* figure : {"contour", "side-views", "fits"})
    if (fs::exists(tmp / (std::string(figure) + "." + a.format))) written += std::string(" ") + figure + "." + a.format;
  moveOut();
  std::cout << listing() << written << "\n";
  return kOk;
}

}  // namespace

void addReportCommand(CLI::App& app, CliContext& ctx, int& result) {
  auto a = std::make_shared<ReportArgs>();
  auto* cmd = app.add_subcommand("report", "Tables, contour plots and exponential fits of a sweep's results");
  cmd->add_option("database", a->dbs,
                  "results database written by ves sweep; two (A B) put two sweeps side by side: "
                  "comparison.csv, comparison.md and difference.png of B - A")
      ->required()
      ->expected(1, 2);
  cmd->add_option("--out", a->out, "folder for the report (default: here)");
  cmd->add_option("--sweep", a->sweep, "sweep id or name (default: the latest in the database; with two, of A)");
  cmd->add_option("--sweep-b", a->sweepB, "with two databases: sweep id or name of B (default: the latest)");
  cmd->add_flag("!--no-plots", a->plots, "write only the CSV and Markdown tables");
  cmd->add_option("--metric", a->metric.name,
                  "the measure to tabulate, plot and fit, one the sweep's world or controllers declared (default: the world's first)");
  cmd->add_option("--group", a->metric.group, "with --metric: that group's value instead of the run's");
  cmd->add_option("--format", a->format, "the figures' format: png (default), svg or pdf")
      ->check(CLI::IsMember({"png", "svg", "pdf"}));
  cmd->callback([&result, &ctx, a] {
    result = guarded([&] {
      if (a->dbs.size() == 2) return compareReport({a->dbs[0], a->dbs[1], a->out, a->sweep, a->sweepB, a->plots}, ctx.reader(), ctx.registry());
      if (!a->sweepB.empty()) throw open::DocumentError("--sweep-b", "needs two databases");
      a->db = a->dbs[0];
      return report(*a, ctx);
    });
  });
}

}  // namespace ves::cli
