// ves report A B: two sweeps over the same axes side by side. Per point: both
// means, the difference B - A and its 95 % confidence interval (Welch), so a
// change of model or of sweep driver is read as numbers, not by eye.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>

#include "report_cells.h"
#include "report_compare.h"
#include "report_folder.h"
#include "report_labels.h"
#include "report_table.h"
#include "ves/open/document_error.h"

namespace ves::cli {
namespace {
namespace fs = std::filesystem;

std::string num(double v, int digits = 6) { return reportNumber(v, digits); }

// Student's t quantile for 97.5 % (Cornish-Fisher from the normal's 1.96):
// within 0.5 % of the table from 3 degrees of freedom on.
double t975(double dof) {
  const double z = 1.959963984540054;
  if (!(dof > 0) || std::isinf(dof)) return z;
  const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
  return z + (z3 + z) / (4 * dof) + (5 * z5 + 16 * z3 + 3 * z) / (96 * dof * dof) +
         (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * dof * dof * dof);
}

struct Pair {
  const ReportCell* a = nullptr;
  const ReportCell* b = nullptr;
  bool both() const { return a && b && a->completed > 0 && b->completed > 0; }
  double diff() const { return b->mean - a->mean; }
  double ci() const {  // half-width; 0 when either side has a single run
    if (a->completed < 2 || b->completed < 2) return 0;
    const double va = a->sd * a->sd / double(a->completed), vb = b->sd * b->sd / double(b->completed);
    if (va + vb == 0) return 0;
    const double dof = (va + vb) * (va + vb) /
                       (va * va / double(a->completed - 1) + vb * vb / double(b->completed - 1));
    return t975(dof) * std::sqrt(va + vb);
  }
};

}  // namespace

int compareReport(const CompareArgs& args, const open::DocumentReader& reader, const plugin::Registry& registry) {
  ReportFolder::check(args.out);
  const SweepCells a = loadSweepCells(args.a, args.sweepA);
  const SweepCells b = loadSweepCells(args.b, args.sweepB);
  if (a.xName != b.xName || a.yName != b.yName)
    throw open::DocumentError(args.b, "sweep " + b.name + " is over " + b.xName + (b.yName.empty() ? "" : " x " + b.yName) +
                                          ", but sweep " + a.name + " of " + args.a + " is over " + a.xName +
                                          (a.yName.empty() ? "" : " x " + a.yName) + ": only sweeps over the same axes compare");
  std::map<std::pair<double, double>, Pair> at;
  for (const ReportCell& c : a.cells) at[{c.x, c.y}].a = &c;
  for (const ReportCell& c : b.cells) at[{c.x, c.y}].b = &c;
  std::size_t shared = 0;
  for (const auto& [k, p] : at) shared += p.a && p.b;
  if (shared == 0) throw open::DocumentError(args.b, "sweeps " + a.name + " and " + b.name + " share no points");

  const ReportFolder folder(args.out, "compare");
  const fs::path& out = folder.out();
  const fs::path& tmp = folder.staging();

  {
    std::ofstream csv(tmp / "comparison.csv");
    csv << a.xName << ',' << (a.yName.empty() ? "(none)" : a.yName)
        << ",runs_a,completed_a,mean_a,sd_a,runs_b,completed_b,mean_b,sd_b,difference,ci95\n";
    for (const auto& [k, p] : at) {
      if (!p.a || !p.b) continue;
      auto side = [](const ReportCell& c) {
        return std::to_string(c.runs) + ',' + std::to_string(c.completed) + ',' + (c.completed ? num(c.mean, 10) : "") +
               ',' + (c.completed ? num(c.sd, 10) : "");
      };
      csv << num(k.first, 12) << ',' << num(k.second, 12) << ',' << side(*p.a) << ',' << side(*p.b) << ','
          << (p.both() ? num(p.diff(), 10) : "") << ',' << (p.both() ? num(p.ci(), 10) : "") << '\n';
    }
    std::set<double> xs, ys;
    for (const auto& [k, p] : at)
      if (p.a && p.b) xs.insert(k.first), ys.insert(k.second);
    std::ofstream md(tmp / "comparison.md");
    md << "# " << b.name << " minus " << a.name << ": difference of mean frames to completion\n\n"
       << "A = " << a.name << " (" << args.a << "), B = " << b.name << " (" << args.b << "). Each cell: mean of A, "
       << "mean of B, and B - A with its 95 % confidence interval (Welch); **bold** where the interval excludes 0. "
       << "Completed runs only; [c/n] where some runs did not complete.\n\nRows: " << a.xName
       << (a.yName.empty() ? "" : "; columns: " + a.yName) << ".\n\n";
    std::vector<double> means;
    for (const auto& [k, p] : at)
      if (p.both()) means.push_back(p.a->mean), means.push_back(p.b->mean);
    const int places = decimalsFor(means);
    writeMarkdownGrid(md, a.xName, a.yName, xs, ys, [&](double xv, double yv) -> std::optional<std::string> {
      auto it = at.find({xv, yv});
      if (it == at.end() || !it->second.both()) return std::nullopt;
      const Pair& p = it->second;
      const double d = p.diff(), ci = p.ci();
      const bool sure = ci > 0 && std::fabs(d) > ci;
      std::string text = fixedNumber(p.a->mean, places) + " / " + fixedNumber(p.b->mean, places) + ": " + (sure ? "**" : "") +
                         (d >= 0 ? "+" : "") + fixedNumber(d, places) + " ± " + fixedNumber(ci, places) + (sure ? "**" : "");
      for (const ReportCell* c : {p.a, p.b})
        if (c->completed < c->runs) text += " [" + std::to_string(c->completed) + '/' + std::to_string(c->runs) + ']';
      return text;
    });
  }
  folder.moveOut();
  bool plotted = false;
  if (args.plots) {
    fs::copy_file(out / "comparison.csv", tmp / "comparison.csv");
    const ReportLabels labels = reportLabels(a.xName, a.yName, a.document, reader, registry);
    const int rc = runAnalysisScript("compare_plots.py", tmp, {labels.x, labels.y, a.name, b.name, labels.time});
    fs::remove(tmp / "comparison.csv");
    if (rc != 0) {
      std::cout << "comparison of " << a.name << " and " << b.name << ": tables written in " << args.out
                << ": comparison.csv comparison.md\n";
      throw std::runtime_error("the plotting script failed, so there is no figure; the tables are written");
    }
    folder.moveOut();
    plotted = true;
  }
  std::cout << "comparison of " << a.name << " (" << args.a << ") and " << b.name << " (" << args.b << "): " << shared
            << " shared points in " << args.out << ": comparison.csv comparison.md" << (plotted ? " difference.png" : "")
            << "\n";
  return 0;
}

}  // namespace ves::cli
