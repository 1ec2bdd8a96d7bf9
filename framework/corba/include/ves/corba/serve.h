#pragma once
// The whole life of a VES server process, so no server main repeats it: SIGINT
// and SIGTERM shut the ORB down cleanly (or call onSignal, which must then see
// to it), the ORB is made, `body` builds and
// activates the servants, announces the key clients use (the one line
// `ves session` waits for, "NAME corbaloc::..."), and runs the ORB; failures
// become a message on stderr and exit code 1.
#include <functional>
#include <string>

#include "ves/corba/orb.h"

namespace ves::corba {

using Announce = std::function<void(const std::string& key)>;
int serve(const std::string& name, const OrbOptions& options, const std::function<void(Orb&, const Announce&)>& body,
          std::function<void()> onSignal = {});

}  // namespace ves::corba
