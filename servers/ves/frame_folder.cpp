#include "frame_folder.h"

#include <unistd.h>

#include <cstdio>
#include <vector>

#include "ves/open/document_error.h"
#include "ves/open/output_target.h"

namespace ves::cli {
namespace fs = std::filesystem;

bool FrameFolder::isFrameFile(const fs::path& p) {
  const std::string n = p.filename().string();
  if (n.size() != 18 || n.rfind("frame-", 0) != 0 || n.substr(14) != ".png") return false;
  return n.find_first_not_of("0123456789", 6) == 14;
}

FrameFolder::FrameFolder(fs::path dir, bool overwrite) {
  const std::string where = "--frames " + dir.string();
  // "frames/" and "frames" are the same folder.
  while (!dir.has_filename() && dir.has_parent_path() && dir != dir.root_path()) dir = dir.parent_path();
  if (dir.empty()) throw open::DocumentError(where, "expected a folder name");
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) throw open::DocumentError(where, "exists and is not a folder");
    const bool empty = fs::is_empty(dir, ec);
    if (!ec && !empty && !overwrite)
      throw open::DocumentError(where, "the folder is not empty; choose a new or empty folder, or add --overwrite "
                                       "to replace only the frame-*.png files in it");
    if (ec) throw open::DocumentError(where, "cannot read the folder: " + ec.message());
  } else {
    const fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
    if (!fs::is_directory(parent, ec)) throw open::DocumentError(where, "folder '" + parent.string() + "' does not exist");
    if (!fs::create_directory(dir, ec) || ec) throw open::DocumentError(where, "cannot create the folder: " + ec.message());
    created_ = true;
  }
  dir_ = dir;
  partial_ = dir / (".ves-frames.partial-" + std::to_string(getpid()));
  if (!fs::create_directory(partial_, ec) || ec) {
    if (created_) fs::remove(dir_, ec);
    throw open::DocumentError(where, "cannot write into the folder: " + ec.message());
  }
}

FrameFolder::~FrameFolder() {
  if (committed_) return;
  std::error_code ec;
  // Only what this object made: its hidden folder (every file in it is one of
  // this run's frames, or a half-written one), and DIR if it made that.
  for (const auto& e : fs::directory_iterator(partial_, ec))
    if (e.is_regular_file(ec)) fs::remove(e.path(), ec);
  fs::remove(partial_, ec);
  if (created_) fs::remove(dir_, ec);  // fails, harmlessly, if someone else put a file there meanwhile
}

void FrameFolder::write(std::uint64_t frame, const std::vector<std::uint8_t>& png) const {
  char name[32];
  std::snprintf(name, sizeof name, "frame-%08llu.png", static_cast<unsigned long long>(frame));
  // A new file in this run's own hidden folder.
  open::OutputTarget out("--frames", partial_ / name, nullptr, {true, false});
  open::writeWhole(out, {reinterpret_cast<const char*>(png.data()), png.size()});
}

void FrameFolder::commit() {
  std::vector<fs::path> old;
  for (const auto& e : fs::directory_iterator(dir_))
    if (e.is_regular_file() && isFrameFile(e.path())) old.push_back(e.path());
  for (const fs::path& p : old) fs::remove(p);
  for (const auto& e : fs::directory_iterator(partial_)) fs::rename(e.path(), dir_ / e.path().filename());
  fs::remove(partial_);
  committed_ = true;
}

}  // namespace ves::cli
