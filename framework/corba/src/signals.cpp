#include "ves/corba/signals.h"

#include <chrono>
#include <csignal>
#include <cstdlib>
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
    // An orderly stop is tried first; a server that is still not gone a
    // second later (a request stuck in a plugin) ends all the same.
    std::thread([sig] {
      std::this_thread::sleep_for(std::chrono::seconds(1));
      std::_Exit(128 + sig);
    }).detach();
    onSignal();
  }).detach();
}

}  // namespace ves::corba
