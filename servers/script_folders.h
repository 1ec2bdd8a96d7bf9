#pragma once
// Where a server runs scripts from. A scenario, sweep or checkpoint that
// names a script (a Python controller's) is a program, and a client chooses
// what it sends: a server runs only scripts under the folders it was started
// with (--scripts DIR, repeated) and the installed examples.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "ves/open/install_layout.h"
#include "ves/plugin/script_policy.h"

namespace ves::servers {

inline void addScriptsOption(CLI::App& app, std::vector<std::string>& folders) {
  app.add_option("--scripts", folders,
                 "a folder whose scripts (Python controllers) this server may run; repeat for more (the installed examples "
                 "always)")
      ->allow_extra_args(false)
      ->check(CLI::ExistingDirectory);
}

inline std::vector<std::filesystem::path> scriptFolders(const std::vector<std::string>& named) {
  std::vector<std::filesystem::path> f(named.begin(), named.end());
  f.push_back(open::shareDir() / "examples");
  return f;
}

inline plugin::ScriptPolicy scriptPolicy(const std::vector<std::string>& named) {
  return plugin::ScriptPolicy::within(scriptFolders(named));
}

// A server's arguments with the options that pass the same folders on to it.
inline std::vector<std::string> withScripts(std::vector<std::string> args, const std::vector<std::string>& named) {
  for (const std::string& f : named) args.insert(args.end(), {"--scripts", std::filesystem::absolute(f).lexically_normal().string()});
  return args;
}

}  // namespace ves::servers
