#pragma once
// The options of a worker unit, worded once for `ves-unit` and for `ves unit`
// (which execs ves-unit, so a unit never loads the rendering libraries).
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "script_folders.h"

namespace ves::servers {

// Tries a run gets before the engine records it as failed (a unit that dies
// or times out on it counts as a try).
inline constexpr int kMaxRunAttempts = 3;

struct UnitOptions {
  std::string engine = "corbaloc::127.0.0.1:17402/Engine";
  std::string listen = "127.0.0.1";
  std::string name;  // default unit-PID
  double timeLimitSeconds = 0;  // leave before this many seconds from the start (a batch job's limit); 0: none
  std::vector<std::string> scripts;  // folders whose scripts the unit may run (script_folders.h)

  std::vector<std::string> toArgs() const {
    std::vector<std::string> a = {"--ce", engine, "--listen", listen};
    if (!name.empty()) a.insert(a.end(), {"--name", name});
    if (timeLimitSeconds > 0) a.insert(a.end(), {"--time-limit", std::to_string(timeLimitSeconds)});
    return withScripts(std::move(a), scripts);
  }
};

inline void addUnitOptions(CLI::App& app, UnitOptions& o) {
  app.add_option("--ce", o.engine, "the engine's address (corbaloc::HOST:PORT/Engine or corbaname)");
  app.add_option("--listen", o.listen, "address the engine reaches this unit on");
  app.add_option("--name", o.name, "name recorded with each run (default unit-PID)");
  app.add_option("--time-limit", o.timeLimitSeconds,
                 "seconds from now by which the unit must be gone: it takes no run it could not finish in time")
      ->check(CLI::NonNegativeNumber);
  addScriptsOption(app, o.scripts);
}

}  // namespace ves::servers
