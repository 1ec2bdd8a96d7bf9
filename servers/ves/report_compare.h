#pragma once
// ves report A B --out DIR: two sweeps side by side (see report_compare.cpp).
#include <filesystem>
#include <string>
#include <vector>

#include "ves/open/document_reader.h"
#include "ves/plugin/registry.h"

namespace ves::cli {

struct CompareArgs {
  std::string a, b, out = ".", sweepA, sweepB;
  bool plots = true;
};

int compareReport(const CompareArgs& args, const open::DocumentReader& reader, const plugin::Registry& registry);

// Runs share/analysis/SCRIPT DIR ARGS... with Debian's python3; its exit status.
int runAnalysisScript(const std::string& script, const std::filesystem::path& dir, const std::vector<std::string>& args);

}  // namespace ves::cli
