#pragma once
// The folder `ves run --frames DIR` writes into. VES never deletes what it did
// not create: DIR must be new or empty; with `overwrite` it may hold other
// files, and only VES's own frame-*.png files in it are replaced. Frames are
// written into a hidden folder inside DIR and moved into place by commit(), so
// a run that fails leaves DIR as it found it (or not at all, if VES made it).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace ves::cli {

class FrameFolder {
 public:
  // Throws open::DocumentError (exit 2) before anything is written.
  FrameFolder(std::filesystem::path dir, bool overwrite);
  ~FrameFolder();
  FrameFolder(const FrameFolder&) = delete;
  FrameFolder& operator=(const FrameFolder&) = delete;

  // Writes frame's PNG (checked: a full disk fails the run, naming the file).
  void write(std::uint64_t frame, const std::vector<std::uint8_t>& png) const;
  void commit();

  static bool isFrameFile(const std::filesystem::path& p);

 private:
  std::filesystem::path dir_, partial_;
  bool created_ = false, committed_ = false;
};

}  // namespace ves::cli
