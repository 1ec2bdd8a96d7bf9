// ves validate FILE...: schema-checks every file; scenarios are also checked
// against the plugins (labels, parameters) and the world's rules (shape), and
// sweeps as ves sweep checks them before any run.
#include <iostream>

#include "commands.h"
#include "ves/open/document_error.h"
#include "ves/open/scenario.h"
#include "ves/open/scenario_loader.h"
#include "ves/open/sweep.h"
#include "ves/plugin/simulation.h"
#include "ves/plugin/sweep_check.h"

namespace ves::cli {

void addValidateCommand(CLI::App& app, CliContext& ctx, int& result) {
  auto* cmd = app.add_subcommand("validate", "Check documents against the schemas (and scenarios against the plugins)");
  auto files = std::make_shared<std::vector<std::string>>();
  cmd->add_option("files", *files, "documents to check")->required();
  cmd->callback([&ctx, &result, files] {
    int worst = kOk;
    for (const std::string& f : *files) {
      int code = guarded([&] {
        open::Element root = ctx.reader().readFile(f);
        if (root.name == "scenario") plugin::Simulation check(open::loadScenario(ctx.reader(), f, {}), ctx.registry());
        // A sweep is checked as ves sweep checks it: its scenario, and every axis value against the plugins.
        if (root.name == "sweep")
          plugin::checkSweep(open::Sweep::fromElement(open::Sweep::resolve(ctx.reader(), f)), ctx.reader(), ctx.registry());
        std::cout << f << ": ok (" << root.name << ")\n";
        return kOk;
      });
      worst = std::max(worst, code);
    }
    result = worst;
  });
}

}  // namespace ves::cli
