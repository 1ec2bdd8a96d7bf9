#pragma once
// Error codes carried by ves::Error, and the conversions every servant uses so
// no server repeats them.
#include <functional>
#include <stdexcept>
#include <string>

namespace ves::corba {

enum class ErrorCode : int {
  badDocument = 1,  // schema or syntax fault in a request document (line/column set)
  badRequest = 2,   // a parameter or command the server cannot act on
  notLoaded = 3,    // no scenario loaded yet
  unavailable = 4,  // a server this one needs is not answering
  internal = 5,
  leaving = 6,      // a unit that is leaving (time limit, SIGTERM): run it elsewhere; not the run's fault
  timedOut = 7,     // a run that passed its sweep's run-timeout: failed, not tried again
};

// A request that needs a loaded world when there is none; servants answer it
// as ErrorCode::notLoaded (so a conductor can say why the world is gone).
struct NotLoaded : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

}  // namespace ves::corba
