#include "ves/corba/chunked_step.h"

#include <algorithm>
#include <chrono>
#include <string>

namespace ves::corba {
namespace {
std::uint64_t frameOf(::ves::Conductor_ptr c) {
  CORBA::String_var xml = c->state();
  const std::string s = xml.in();
  const auto at = s.find(" frame=\"");
  return at == std::string::npos ? 0 : std::stoull(s.substr(at + 8));
}
}  // namespace

StepOutcome stepInChunks(::ves::Conductor_ptr c, std::uint64_t frames) {
  using Clock = std::chrono::steady_clock;
  constexpr double kChunkSeconds = 0.25;
  StepOutcome out;
  out.frame = frameOf(c);
  std::uint64_t left = frames, chunk = 60;
  do {
    const std::uint64_t ask = std::min(left, chunk);
    const auto t0 = Clock::now();
    const std::uint64_t now = c->step(static_cast<CORBA::ULong>(ask));
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    const std::uint64_t done = now >= out.frame ? now - out.frame : 0;
    out.frame = now;
    if (done < ask) {
      out.cut = true;
      break;
    }
    left -= ask;
    // Aim for chunks of about kChunkSeconds of the world's work.
    if (seconds < kChunkSeconds / 2) chunk = std::min<std::uint64_t>(chunk * 2, 1u << 24);
    else if (seconds > kChunkSeconds * 2) chunk = std::max<std::uint64_t>(chunk / 2, 1);
  } while (left > 0);
  return out;
}

}  // namespace ves::corba
