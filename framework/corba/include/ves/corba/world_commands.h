#pragma once
// VE-Open <command> documents on a World servant: each command name maps to
// the servant's own typed method, so there is one table, not a chain of
// string comparisons in every server.
#include <string>

#include "ves/corba/ves.hh"
#include "ves/open/command.h"
#include "ves/open/document_reader.h"

namespace ves::corba {

// Validates a <command> request, runs it on `world` and answers the world's
// <state> document. Bad documents throw open::DocumentError; unknown names raise
// ves::Error listing the known ones.
std::string runCommand(POA_ves::World& world, const open::DocumentReader& reader, const char* commandXml);
std::string knownCommands();

}  // namespace ves::corba
