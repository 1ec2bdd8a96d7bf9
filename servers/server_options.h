#pragma once
// The options every VES server takes, worded once: where it listens and
// whether it also registers in a naming service.
#include <CLI/CLI.hpp>
#include <string>

#include "ves/corba/orb.h"

namespace ves::servers {

inline void addServerOptions(CLI::App& app, corba::OrbOptions& o, const std::string& key, int defaultPort) {
  o.port = defaultPort;
  app.add_option("--port", o.port, "TCP port (corbaloc::HOST:PORT/" + key + "); 0 picks a free one, announced as an IOR");
  app.add_option("--listen", o.listen, "address to listen on");
  app.add_option("--naming", o.naming, "also register in this omniNames (corbaname::HOST:PORT)");
  app.callback([&o] { o.ephemeral = o.port == 0; });
}

}  // namespace ves::servers
