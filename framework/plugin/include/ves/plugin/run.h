#pragma once
// Runs a Simulation to its end: the frame the last block attaches, or the
// frame limit. Used by `ves run` and by worker units alike.
#include <cstdint>
#include <functional>

#include "ves/open/result.h"
#include "ves/plugin/simulation.h"

namespace ves::plugin {

struct RunOptions {
  std::uint64_t framesMax = 200000;
  // An agent that moved less than stuckDistance over the last stuckWindow
  // frames of the run counts as stuck.
  std::uint64_t stuckWindow = 600;
  double stuckDistance = 1.0;
  std::function<void(const Simulation&)> afterFrame;  // observers: traces, renderers
};

open::Result runToEnd(Simulation& sim, const RunOptions& options);

}  // namespace ves::plugin
