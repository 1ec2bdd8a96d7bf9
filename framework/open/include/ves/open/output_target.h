#pragma once
// Where one output goes, decided before anything is written, so VES never
// replaces what it did not make:
// - a new file, or a regular file VES wrote before (recognised by its own
//   mark: a header line, a PNG text chunk, the MP4's comment), is written to a
//   staging file beside it and renamed over it only when complete;
// - a regular file VES did not write is replaced only when the user asked
//   (--overwrite);
// - a symbolic link is followed: its target is what is written, the link stays;
// - a FIFO or a character device (/dev/null, /dev/stdout) is written in place,
//   never replaced, unless the output needs a file it can seek in (MP4);
// - anything else (a folder, a socket, a block device) is refused.
// Every refusal is an open::DocumentError naming the option and the path (bad
// input); a write that fails is a std::runtime_error naming them too.
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <string_view>

namespace ves::open {

// True when the file at the path is one VES wrote (it may read the file).
using OwnFileTest = std::function<bool(const std::filesystem::path&)>;

// Tests for VES's own outputs.
OwnFileTest firstLineIs(std::string header);           // a CSV's header line
OwnFileTest startsWithin(std::string mark, std::size_t bytes);  // mark in the first `bytes` bytes
OwnFileTest endsWithin(std::string mark, std::size_t bytes);    // mark in the last `bytes` bytes
OwnFileTest isCheckpointDocument();                             // a <checkpoint> VES saved

struct OutputRules {
  bool overwrite = false;  // a regular file VES did not write may be replaced
  bool seekable = false;   // the writer needs a regular file (refuse FIFOs and devices)
};

class OutputTarget {
 public:
  // `option` names the output in messages ("--placements"). Throws
  // DocumentError("OPTION PATH", reason) for a path VES may not write.
  OutputTarget(std::string option, std::filesystem::path path, OwnFileTest isOwn, OutputRules rules = {});
  ~OutputTarget();  // an uncommitted staging file is removed
  OutputTarget(const OutputTarget&) = delete;
  OutputTarget& operator=(const OutputTarget&) = delete;

  // Where the writer puts the whole output: the staging file, or the node itself.
  const std::filesystem::path& writePath() const { return writePath_; }
  bool inPlace() const { return inPlace_; }
  // Makes the output visible under its name (no-op in place).
  void commit();
  // Removes what was written so far (the staging file); for a failed output.
  void abandon();
  std::string where() const { return option_ + " " + path_.string(); }

 private:
  std::string option_;
  std::filesystem::path path_;      // as the user gave it
  std::filesystem::path target_;    // after following links
  std::filesystem::path writePath_;
  bool inPlace_ = false, done_ = false;
};

// An OutputTarget written through a stream; commit() checks every write and
// the close, and on failure removes the staging file and throws
// std::runtime_error("OPTION PATH: write failed: REASON").
class OutputStream {
 public:
  OutputStream(std::string option, std::filesystem::path path, OwnFileTest isOwn, OutputRules rules = {});
  std::ofstream& stream() { return out_; }
  void commit();

 private:
  OutputTarget target_;
  std::ofstream out_;
};

// Writes bytes to an OutputTarget and commits it, checking every write and the close.
void writeWhole(OutputTarget& target, std::string_view bytes);

}  // namespace ves::open
