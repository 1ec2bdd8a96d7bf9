#include "sweep_progress.h"

#include <cstdio>
#include <iostream>

namespace ves::cli {

std::string formatDuration(double s) {
  if (s < 0 || s > 1e7) return "--:--";
  const long t = static_cast<long>(s + 0.5);
  char buf[32];
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
  return buf;
}

void SweepProgress::show(const SweepCounts& c, bool final, const std::string& note) {
  const std::size_t finished = c.done + c.skipped + c.failed;
  // Rate and ETA from this session's runs only: skipped ones cost nothing.
  const double rate = c.elapsed > 0 ? static_cast<double>(c.done + c.failed) / c.elapsed : 0;
  const double eta = rate > 0 ? static_cast<double>(c.total - finished) / rate : -1;
  char stats[160];
  std::snprintf(stats, sizeof stats, "%zu/%zu runs  %.1f runs/s  ETA %s  failed %zu  units %zu%s%s", finished, c.total,
                rate, formatDuration(eta).c_str(), c.failed, c.units, note.empty() ? "" : "  ", note.c_str());
  if (terminal_) {
    constexpr int width = 30;
    const int filled = c.total ? static_cast<int>(width * finished / c.total) : width;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(width, '.');
    std::cerr << "\r[" << bar << "] " << stats << "\033[K" << (final ? "\n" : "") << std::flush;
    return;
  }
  const auto now = std::chrono::steady_clock::now();
  if (!final && now - lastLine_ < std::chrono::seconds(5)) return;
  lastLine_ = now;
  std::cerr << "sweep: " << stats << "\n" << std::flush;
}

}  // namespace ves::cli
