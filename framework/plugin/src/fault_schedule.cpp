#include "fault_schedule.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ves::plugin {

FaultSchedule::FaultSchedule(const open::FaultSettings& f, const core::SeedSequence& seeds, int agents, double dt) {
  constexpr std::uint64_t kNever = std::numeric_limits<std::uint64_t>::max();
  failAt_.assign(static_cast<std::size_t>(agents), kNever);
  const double perFrame = f.agentFailure / 60.0 * dt;  // an exponential time to failure
  if (perFrame > 0)
    for (int a = 0; a < agents; ++a) {
      core::Rng r = seeds.stream("faults.failure", static_cast<std::uint64_t>(a));
      const double u = 1.0 - r.uniform();  // (0, 1]
      const double frames = std::ceil(-std::log(u) / perFrame);
      if (frames < 1e18) failAt_[static_cast<std::size_t>(a)] = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(frames));
    }
  window_ = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(f.pauseSeconds / dt)));
  pauseChance_ = std::min(1.0, f.pauseRate / 60.0 * f.pauseSeconds);
  pauseRoot_ = seeds.stream("faults.pause").next();
}

bool FaultSchedule::paused(int agent, std::uint64_t frame) const {
  if (pauseChance_ <= 0) return false;
  const std::uint64_t k = frame / window_;
  if (k == 0) return false;  // every agent starts working
  std::uint64_t s = pauseRoot_ ^ (static_cast<std::uint64_t>(agent) * 0x9E3779B97F4A7C15ull) ^ (k * 0xD1B54A32D192ED03ull);
  const std::uint64_t h = core::splitmix64(s);
  return static_cast<double>(h >> 11) * 0x1.0p-53 < pauseChance_;
}

}  // namespace ves::plugin
