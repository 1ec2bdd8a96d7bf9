#pragma once
// VE-Open <command> documents on a World servant: each command name maps to
// the servant's own typed method, so there is one table, not a chain of
// string comparisons in every server.
#include <string>

#include "ves/corba/ves.hh"
#include "ves/open/command.h"

namespace ves::corba {

// Runs a validated command on `world`; answers the world's <state> document.
// Unknown names raise ves::Error listing the known ones.
std::string runCommand(POA_ves::World& world, const open::Command& command);
std::string knownCommands();

}  // namespace ves::corba
