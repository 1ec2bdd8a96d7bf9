// ves web [--conductor ADDR] [--listen ADDR] [--port N] [--token T]: the live
// browser view of a session. The server is share/ves/web/ves_web.py (aiohttp
// over the ves module); this command only finds it and the module and hands
// over the arguments, which the server checks itself (one parser, one set of
// messages).
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include "commands.h"
#include "python_interpreter.h"
#include "ves/open/install_layout.h"

namespace ves::cli {

void addWebCommand(CLI::App& app, CliContext&, int& result) {
  auto* cmd = app.add_subcommand("web", "Serve a live view of a session to a browser (see ves web --help)");
  cmd->set_help_flag();  // --help goes to the server, which knows its options
  cmd->allow_extras();
  cmd->callback([cmd, &result] {
    const std::filesystem::path script = open::shareDir() / "web" / "ves_web.py";
    if (!std::filesystem::exists(script)) {
      std::cerr << "ves web: " << script.string() << " is missing (an incomplete install?)\n";
      result = kFailure;
      return;
    }
    const char* old = std::getenv("PYTHONPATH");
    const std::string path = vesModuleDir().string() + (old && *old ? std::string(":") + old : "");
    setenv("PYTHONPATH", path.c_str(), 1);
    std::vector<std::string> argv{pythonInterpreter(), script.string()};
    for (const std::string& a : cmd->remaining()) argv.push_back(a);
    std::vector<char*> c;
    for (std::string& s : argv) c.push_back(s.data());
    c.push_back(nullptr);
    std::cout.flush();
    execvp(c[0], c.data());
    std::cerr << "ves web: cannot start " << argv[0] << ": " << std::strerror(errno) << "\n";
    result = kFailure;
  });
}

}  // namespace ves::cli
