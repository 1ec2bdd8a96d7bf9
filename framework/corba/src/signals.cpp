#include "ves/corba/signals.h"

#include <csignal>
#include <pthread.h>
#include <thread>

namespace ves::corba {

void handleTerminationSignals(std::function<void()> onSignal) {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread([set, onSignal = std::move(onSignal)] {
    int sig = 0;
    sigwait(&set, &sig);
    onSignal();
  }).detach();
}

}  // namespace ves::corba
