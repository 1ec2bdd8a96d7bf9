#pragma once
// ves report A B --out DIR: two sweeps side by side (see report_compare.cpp).
#include <filesystem>
#include <string>
#include <vector>

namespace ves::cli {

struct CompareArgs {
  std::string a, b, out = ".", sweepA, sweepB;
  bool plots = true;
};

int compareReport(const CompareArgs& args);

// Runs share/analysis/SCRIPT DIR ARGS... with Debian's python3; its exit status.
int runAnalysisScript(const std::string& script, const std::filesystem::path& dir, const std::vector<std::string>& args);

}  // namespace ves::cli
