#include "ves/corba/serve.h"

#include <mutex>
#include <iostream>

#include "ves/corba/signals.h"

namespace ves::corba {

int serve(const std::string& name, const OrbOptions& options, const std::function<void(Orb&, const Announce&)>& body,
          std::function<void()> onSignal) {
  // The signal waiter may fire at any time, so the ORB it stops is handed over
  // under a lock: it never sees one that is being destroyed.
  struct Running {
    std::mutex m;
    Orb* orb = nullptr;
    bool signalled = false;
    std::function<void()> onSignal;
  };
  static Running running;  // the waiter thread is detached and may outlive this call
  // First, before any ORB thread exists, so the signals reach only our waiter.
  running.onSignal = std::move(onSignal);
  handleTerminationSignals([] {
    std::lock_guard<std::mutex> l(running.m);
    running.signalled = true;
    if (running.orb) running.onSignal ? running.onSignal() : running.orb->shutdown();
  });
  auto hand = [](Orb* orb) {
    std::lock_guard<std::mutex> l(running.m);
    running.orb = orb;
    if (orb && running.signalled) running.onSignal ? running.onSignal() : orb->shutdown();  // a signal before we served
  };
  try {
    Orb orb(options);
    struct Unhand {  // destroyed before orb, however body ends
      decltype(hand)& h;
      ~Unhand() { h(nullptr); }
    } unhand{hand};
    body(orb, [&](const std::string& key) {
      if (!options.naming.empty()) orb.bindName(key);
      hand(&orb);
      std::cout << name << " " << orb.address(key) << std::endl;
    });
  } catch (const CORBA::Exception& e) {
    std::cerr << "ves-" << name << ": " << e._name() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "ves-" << name << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace ves::corba
