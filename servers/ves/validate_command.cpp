// ves validate FILE...: schema-checks every file; scenarios are also checked
// against the plugins (labels, parameters) and the world's rules (shape).
#include <iostream>

#include "commands.h"
#include "ves/open/document_error.h"
#include "ves/open/scenario.h"
#include "ves/plugin/simulation.h"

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
        if (root.name == "scenario") plugin::Simulation check(open::Scenario::fromElement(root), ctx.registry());
        std::cout << f << ": ok (" << root.name << ")\n";
        return kOk;
      });
      worst = std::max(worst, code);
    }
    result = worst;
  });
}

}  // namespace ves::cli
