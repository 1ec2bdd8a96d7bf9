// ves validate FILE...: schema-checks every file; scenarios are also checked
// against the plugins (labels, parameters) and the world's rules (shape), and
// sweeps as ves sweep checks them before any run. It reports every fault it
// can find (up to kMostErrors a file), in file order: all schema faults first
// (the document's form decides what else can be read), then every plugin use's.
#include <iostream>

#include "commands.h"
#include "ves/open/document_error.h"
#include "ves/open/scenario.h"
#include "ves/open/scenario_loader.h"
#include "ves/open/sweep.h"
#include "ves/open/document_reader.h"
#include "ves/plugin/scenario_check.h"
#include "ves/plugin/simulation.h"
#include "ves/plugin/sweep_check.h"

namespace ves::cli {

namespace {
constexpr std::size_t kMostErrors = 20;

// Each fault on its own line; a count after several.
int report(const std::string& file, const std::vector<open::DocumentError>& errors) {
  for (const open::DocumentError& e : errors) std::cerr << "ves: " << e.what() << "\n";
  if (errors.size() > 1)
    std::cerr << "ves: " << file << ": " << errors.size() << (errors.size() == kMostErrors ? " errors or more" : " errors") << "\n";
  return kBadInput;
}
}  // namespace

void addValidateCommand(CLI::App& app, CliContext& ctx, int& result) {
  auto* cmd = app.add_subcommand("validate", "Check documents against the schemas (and scenarios against the plugins)");
  auto files = std::make_shared<std::vector<std::string>>();
  cmd->add_option("files", *files, "documents to check")->required();
  cmd->callback([&ctx, &result, files] {
    int worst = kOk;
    for (const std::string& f : *files) {
      int code = guarded([&] {
        open::Element root;
        if (auto errors = ctx.reader().allErrorsInFile(f, kMostErrors, &root); !errors.empty()) return report(f, errors);
        if (root.name == "scenario") {
          const open::Scenario scenario = open::Scenario::fromElement(root);
          if (auto errors = plugin::pluginErrors(scenario, ctx.registry(), kMostErrors); !errors.empty()) return report(f, errors);
          // A script is compiled, never run: validating a file runs nothing of it.
          plugin::Simulation check(scenario, ctx.registry(), plugin::ScriptPolicy::anywhere().compileOnly());
        }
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
