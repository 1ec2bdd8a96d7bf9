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
  // An agent that moved less than stuckBodyLengths of its own size over the
  // last stuckWindow frames of the run, though its drive was still asking to
  // move in the last frame, counts as stuck (in body lengths, so a
  // metre-scale world's healthy robots are not counted as stuck; one standing
  // still by choice, as a resting forager, is not stuck).
  std::uint64_t stuckWindow = 600;
  double stuckBodyLengths = 1.0;
  std::function<void(const Simulation&)> afterFrame;  // observers: traces, renderers
};

open::Result runToEnd(Simulation& sim, const RunOptions& options);

}  // namespace ves::plugin
