#pragma once
// A long step(n), as every client of a conductor makes it: in chunks of about
// a quarter of a second's work each. A client that goes away then leaves the
// world stepping for one chunk at most, and another client's pause (or a new
// world, or the run's end) shows as a chunk that comes back short, which ends
// the step.
#include <cstdint>

#include "ves/corba/ves.hh"

namespace ves::corba {

struct StepOutcome {
  std::uint64_t frame = 0;  // where the world is now
  bool cut = false;         // fewer frames than asked: the run ended, or another client paused or reset it
};

StepOutcome stepInChunks(::ves::Conductor_ptr conductor, std::uint64_t frames);

}  // namespace ves::corba
