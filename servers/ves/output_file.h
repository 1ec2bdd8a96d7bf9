#pragma once
// A file that appears only when complete: written to NAME.partial and renamed
// on commit(); removed if never committed (a failed run leaves nothing).
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace ves::cli {

class OutputFile {
 public:
  explicit OutputFile(std::filesystem::path path) : path_(std::move(path)), tmp_(path_.string() + ".partial") {
    out_.open(tmp_, std::ios::binary | std::ios::trunc);
    if (!out_) throw std::runtime_error(path_.string() + ": cannot open for writing");
  }
  ~OutputFile() {
    if (!committed_) {
      out_.close();
      std::error_code ec;
      std::filesystem::remove(tmp_, ec);
    }
  }
  std::ofstream& stream() { return out_; }
  void commit() {
    out_.close();
    if (!out_) throw std::runtime_error(path_.string() + ": write failed");
    std::filesystem::rename(tmp_, path_);
    committed_ = true;
  }

 private:
  std::filesystem::path path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace ves::cli
