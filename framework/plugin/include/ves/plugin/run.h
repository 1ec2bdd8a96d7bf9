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
  // An agent whose drive asked it to move over the last complete window of
  // stuckWindow frames, but that covered less than stuckShare of the path it
  // asked for (its path frame by frame, not its net displacement: a robot
  // circling or hovering round a light covers its path), counts as stuck. One
  // standing still by choice (a resting forager, a builder told speed 0) asked
  // for no path and is not stuck.
  std::uint64_t stuckWindow = 600;
  double stuckShare = 0.1;
  std::function<void(const Simulation&)> afterFrame;  // observers: traces, renderers
};

open::Result runToEnd(Simulation& sim, const RunOptions& options);

}  // namespace ves::plugin
