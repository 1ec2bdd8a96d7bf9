#include "ves/corba/serve.h"

#include <atomic>
#include <iostream>

#include "ves/corba/signals.h"

namespace ves::corba {

int serve(const std::string& name, const OrbOptions& options, const std::function<void(Orb&, const Announce&)>& body) {
  std::atomic<Orb*> running{nullptr};
  // First, before any ORB thread exists, so the signals reach only our waiter.
  handleTerminationSignals([&running] {
    if (Orb* orb = running.load()) orb->shutdown();
  });
  try {
    Orb orb(options);
    body(orb, [&](const std::string& key) {
      if (!options.naming.empty()) orb.bindName(key);
      running = &orb;
      std::cout << name << " " << orb.address(key) << std::endl;
    });
    running = nullptr;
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
