#include "report_folder.h"

#include <unistd.h>

#include "ves/open/document_error.h"

namespace ves::cli {
namespace fs = std::filesystem;

namespace {
// "report/" and "report" are the same folder.
fs::path folderPath(const std::string& out) {
  fs::path p = out;
  while (!p.has_filename() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  return p;
}
}  // namespace

void ReportFolder::check(const std::string& out) {
  const fs::path p = folderPath(out);
  std::error_code ec;
  if (fs::exists(p, ec) && !fs::is_directory(p, ec)) throw open::DocumentError("--out " + out, "exists and is not a folder");
  const fs::path parent = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  if (!fs::exists(p, ec) && !fs::is_directory(parent, ec))
    throw open::DocumentError("--out " + out, "folder '" + parent.string() + "' does not exist");
}

ReportFolder::ReportFolder(const std::string& out, const std::string& tag) : out_(folderPath(out)) {
  check(out);
  if (!fs::exists(out_)) created_ = fs::create_directory(out_);
  staging_ = out_ / ("." + tag + ".partial-" + std::to_string(getpid()));
  fs::create_directory(staging_);
}

ReportFolder::~ReportFolder() {
  std::error_code e;
  for (const auto& f : fs::directory_iterator(staging_, e)) fs::remove(f.path(), e);
  fs::remove(staging_, e);
  // A folder this report made and never filled goes again with its failure.
  if (created_ && fs::is_empty(out_, e)) fs::remove(out_, e);
}

void ReportFolder::moveOut() const {
  for (const auto& e : fs::directory_iterator(staging_)) fs::rename(e.path(), out_ / e.path().filename());
}

}  // namespace ves::cli
