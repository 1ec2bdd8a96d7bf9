#pragma once
// What `ves sweep` shows while it waits: a live bar on a terminal, a plain
// line every few seconds otherwise.
#include <chrono>
#include <cstddef>
#include <string>

namespace ves::cli {

struct SweepCounts {
  std::size_t total = 0, done = 0, skipped = 0, failed = 0, running = 0, retried = 0, units = 0;
  std::size_t unwritten = 0;  // ended but not committed (writeError says why)
  std::string writeError;
  double elapsed = 0;
};

class SweepProgress {
 public:
  explicit SweepProgress(bool terminal) : terminal_(terminal) {}
  // note: appended to the line (e.g. what Slurm says of the units)
  void show(const SweepCounts& c, bool final = false, const std::string& note = {});

 private:
  bool terminal_;
  std::chrono::steady_clock::time_point lastLine_{};
};

std::string formatDuration(double seconds);

}  // namespace ves::cli
