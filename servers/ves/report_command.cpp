// ves report DB: the thesis's analysis of a sweep. Every number comes from SQL
// over the runs table (means, standard deviations, counts) and from the
// exponential fit here; the plotting script only draws the CSVs written here.
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>

#include "commands.h"
#include "database.h"
#include "report_fit.h"
#include "ves/open/document_error.h"
#include "ves/open/install_layout.h"

namespace ves::cli {
namespace {

namespace fs = std::filesystem;
using results::asDouble;
using results::asText;
using results::Value;

struct ReportArgs {
  std::string db, out = ".", sweep;
  bool plots = true;
};

struct Cell {
  double x, y;
  std::int64_t runs, completed;
  double mean, sd;
};

std::string num(double v, int digits = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string python() {
  if (const char* p = std::getenv("VES_PYTHON")) return p;
  // Debian's interpreter is the one python3-matplotlib is installed for.
  return fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

int runPlots(const fs::path& dir, const std::string& xLabel, const std::string& yLabel) {
  const fs::path script = open::shareDir() / "analysis" / "plots.py";
  pid_t pid = fork();
  if (pid == 0) {
    const std::string py = python();
    execlp(py.c_str(), py.c_str(), script.c_str(), dir.c_str(), xLabel.c_str(), yLabel.c_str(), nullptr);
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

int report(const ReportArgs& a) {
  std::error_code ec;
  if (!fs::exists(a.db, ec)) throw open::DocumentError(a.db, "no such database");
  if (!fs::is_regular_file(a.db, ec)) throw open::DocumentError(a.db, "is not a file");
  const fs::path outParent = fs::path(a.out).parent_path().empty() ? fs::path(".") : fs::path(a.out).parent_path();
  if (fs::exists(a.out, ec) && !fs::is_directory(a.out, ec))
    throw open::DocumentError("--out " + a.out, "exists and is not a folder");
  if (!fs::exists(a.out, ec) && !fs::is_directory(outParent, ec))
    throw open::DocumentError("--out " + a.out, "folder '" + outParent.string() + "' does not exist");
  results::Database db(a.db, results::Database::Mode::readOnly);
  // A file that is not SQLite, or SQLite without VES's tables, is named as such
  // instead of surfacing SQLite's words.
  try {
    auto tables = db.query("SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name IN ('sweeps', 'runs')");
    if (std::get<std::int64_t>(tables.at(0).at(0)) != 2) throw std::runtime_error("no VES tables");
  } catch (const std::exception&) {
    throw open::DocumentError(a.db, "is not a VES results database (made by ves sweep)");
  }
  // Which sweep: the one asked for (id or name), else the latest submitted.
  auto sweeps = db.query(
      "SELECT id, name, axes, runs FROM sweeps WHERE ? = '' OR id = ? OR name = ? ORDER BY submitted DESC, rowid DESC",
      {a.sweep, a.sweep, a.sweep});
  if (sweeps.empty())
    throw open::DocumentError(a.db, a.sweep.empty() ? "the database holds no sweep" : "no sweep " + a.sweep + " in it");
  const std::string id = asText(sweeps[0][0]), name = asText(sweeps[0][1]), axesText = asText(sweeps[0][2]);
  std::vector<std::string> axes;
  for (std::size_t at = 0; !axesText.empty() && at <= axesText.size();) {
    std::size_t comma = axesText.find(',', at);
    if (comma == std::string::npos) comma = axesText.size();
    axes.push_back(axesText.substr(at, comma - at));
    at = comma + 1;
  }
  if (axes.empty()) throw open::DocumentError(a.db, "sweep " + name + " has no axes to tabulate");
  const std::string x = results::quoteIdentifier(axes[0]);
  const std::string y = axes.size() > 1 ? results::quoteIdentifier(axes[1]) : "0";
  // Mean and standard deviation over completed runs; runs that hit the frame
  // limit or failed are counted but not averaged.
  auto rows = db.query("SELECT " + x + ", " + y +
                           ", COUNT(*), SUM(completed), AVG(CASE WHEN completed=1 THEN frames END),"
                           " SUM(CASE WHEN completed=1 THEN frames*1.0*frames END),"
                           " SUM(CASE WHEN completed=1 THEN 1 ELSE 0 END)"
                           " FROM runs WHERE sweep_id = ? GROUP BY 1, 2 ORDER BY 1, 2",
                       {id});
  if (rows.empty()) throw open::DocumentError(a.db, "sweep " + name + " has no runs yet");
  std::vector<Cell> cells;
  for (const auto& r : rows) {
    Cell c{asDouble(r[0]), asDouble(r[1]), std::get<std::int64_t>(r[2]), std::get<std::int64_t>(r[6]), 0, 0};
    if (c.completed > 0) {
      c.mean = asDouble(r[4]);
      const double n = static_cast<double>(c.completed);
      c.sd = c.completed > 1 ? std::sqrt(std::max(0.0, (asDouble(r[5]) - n * c.mean * c.mean) / (n - 1))) : 0;
    }
    cells.push_back(c);
  }

  // Written into a hidden folder of this run's own, then moved into --out: the
  // tables first, so a plotting failure loses only the plots.
  if (!fs::exists(a.out)) fs::create_directory(a.out);
  const fs::path tmp = fs::path(a.out) / (".report.partial-" + std::to_string(getpid()));
  fs::create_directory(tmp);
  struct RemoveTmp {
    const fs::path& dir;
    ~RemoveTmp() {
      std::error_code e;
      for (const auto& f : fs::directory_iterator(dir, e)) fs::remove(f.path(), e);
      fs::remove(dir, e);
    }
  } removeTmp{tmp};
  auto moveOut = [&] {
    for (const auto& e : fs::directory_iterator(tmp)) fs::rename(e.path(), fs::path(a.out) / e.path().filename());
  };
  const std::string xName = axes[0], yName = axes.size() > 1 ? axes[1] : "";
  {
    std::ofstream csv(tmp / "table.csv");
    csv << "x,y,runs,completed,mean_frames,sd_frames\n";
    for (const Cell& c : cells)
      csv << num(c.x, 12) << ',' << num(c.y, 12) << ',' << c.runs << ',' << c.completed << ','
          << (c.completed ? num(c.mean, 10) : "") << ',' << (c.completed ? num(c.sd, 10) : "") << '\n';
    std::set<double> xs, ys;
    for (const Cell& c : cells) {
      xs.insert(c.x);
      ys.insert(c.y);
    }
    std::map<std::pair<double, double>, const Cell*> at;
    for (const Cell& c : cells) at[{c.x, c.y}] = &c;
    std::ofstream md(tmp / "table.md");
    md << "# " << name << ": mean frames to completion (standard deviation)\n\n"
       << "Rows: " << xName << (yName.empty() ? "" : "; columns: " + yName) << ". Completed runs only; "
       << "a cell with incomplete runs shows how many completed, e.g. [4/5].\n\n| " << xName << " |";
    for (double v : ys) md << ' ' << (yName.empty() ? "frames" : num(v)) << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < ys.size(); ++i) md << "---|";
    md << '\n';
    for (double xv : xs) {
      md << "| " << num(xv) << " |";
      for (double yv : ys) {
        auto it = at.find({xv, yv});
        if (it == at.end() || !it->second->completed) {
          md << " - |";
          continue;
        }
        const Cell& c = *it->second;
        md << ' ' << num(std::round(c.mean), 10) << " (" << num(std::round(c.sd), 10) << ")";
        if (c.completed < c.runs) md << " [" << c.completed << '/' << c.runs << ']';
        md << " |";
      }
      md << '\n';
    }
  }
  // Figure 19: per y (sensor range), T(N) over the first axis.
  std::map<double, std::pair<std::vector<double>, std::vector<double>>> series;
  for (const Cell& c : cells)
    if (c.completed) {
      series[c.y].first.push_back(c.x);
      series[c.y].second.push_back(c.mean);
    }
  {
    std::ofstream fits(tmp / "fits.csv");
    fits << "y,A,T1,K,R2,points\n";
    for (const auto& [yv, pts] : series) {
      const ExponentialFit f = fitExponential(pts.first, pts.second);
      if (!f.ok) continue;
      fits << num(yv, 12) << ',' << num(f.a, 10) << ',' << num(f.t1, 10) << ',' << num(f.k, 10) << ','
           << num(f.r2, 10) << ',' << pts.first.size() << '\n';
    }
  }
  moveOut();
  if (a.plots) {
    for (const char* table : {"table.csv", "fits.csv"}) fs::copy_file(fs::path(a.out) / table, tmp / table);
    if (runPlots(tmp, xName, yName) != 0) {
      std::cout << "report of " << name << " (" << id << "): tables written in " << a.out
                << ": table.csv table.md fits.csv\n";
      throw std::runtime_error("the plotting script failed, so there are no plots (" + python() +
                               ", needs python3-matplotlib); the tables are written");
    }
    fs::remove(tmp / "table.csv");
    fs::remove(tmp / "fits.csv");
    moveOut();
  }
  std::cout << "report of " << name << " (" << id << "): " << cells.size() << " cells from " << a.db << " in "
            << a.out << ": table.csv table.md fits.csv" << (a.plots ? " contour.png side-views.png fits.png" : "")
            << "\n";
  return kOk;
}

}  // namespace

void addReportCommand(CLI::App& app, CliContext&, int& result) {
  auto a = std::make_shared<ReportArgs>();
  auto* cmd = app.add_subcommand("report", "Tables, contour plots and exponential fits of a sweep's results");
  cmd->add_option("database", a->db, "results database written by ves sweep")->required();
  cmd->add_option("--out", a->out, "folder for the report (default: here)");
  cmd->add_option("--sweep", a->sweep, "sweep id or name (default: the latest in the database)");
  cmd->add_flag("!--no-plots", a->plots, "write only the CSV and Markdown tables");
  cmd->callback([&result, a] { result = guarded([&] { return report(*a); }); });
}

}  // namespace ves::cli
