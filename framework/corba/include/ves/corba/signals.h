#pragma once
#include <functional>

namespace ves::corba {

// Blocks SIGINT and SIGTERM in this thread and every thread started after it
// (call it first thing in main), then runs onSignal on a thread of its own when
// one arrives — never inside a signal handler. A process still running a
// second after the signal ends with status 128 + the signal's number.
void handleTerminationSignals(std::function<void()> onSignal);

}  // namespace ves::corba
