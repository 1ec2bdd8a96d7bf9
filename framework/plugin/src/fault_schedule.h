#pragma once
// When each agent fails or pauses under <faults>. Everything follows from the
// run's seed and the frame number (no state between frames), so checkpoints
// and thread counts cannot change it, and the streams are the faults' own.
#include <cstdint>
#include <vector>

#include "ves/core/rng.h"
#include "ves/open/scenario.h"

namespace ves::plugin {

class FaultSchedule {
 public:
  FaultSchedule(const open::FaultSettings& faults, const core::SeedSequence& seeds, int agents, double timestep);

  bool failed(int agent, std::uint64_t frame) const { return frame >= failAt_[static_cast<std::size_t>(agent)]; }
  std::uint64_t failFrame(int agent) const { return failAt_[static_cast<std::size_t>(agent)]; }
  // Pauses start at multiples of the pause length: each such window of an
  // agent is a pause with the chance that gives pause-rate per minute.
  bool paused(int agent, std::uint64_t frame) const;
  bool pauses() const { return pauseChance_ > 0; }

 private:
  std::vector<std::uint64_t> failAt_;  // by agent; ~0 never
  std::uint64_t window_ = 1;           // frames
  double pauseChance_ = 0;
  std::uint64_t pauseRoot_ = 0;
};

}  // namespace ves::plugin
