// ves plugins [LABEL]: the catalogue, with docs and parameters.
#include <iostream>

#include "commands.h"

namespace ves::cli {

void addPluginsCommand(CLI::App& app, CliContext& ctx, int& result) {
  auto* cmd = app.add_subcommand("plugins", "List plugins with their docs and parameters");
  auto label = std::make_shared<std::string>();
  cmd->add_option("label", *label, "show only this plugin");
  cmd->callback([&ctx, &result, label] {
    result = guarded([&] {
      int shown = 0;
      for (const plugin::PluginInfo* p : ctx.registry().all()) {
        if (!label->empty() && p->label != *label) continue;
        ++shown;
        std::cout << plugin::kindName(p->kind) << " " << p->label << " — " << p->doc << "\n";
        for (const plugin::ParamSpec& s : p->params) {
          std::cout << "    " << s.name << " (" << plugin::typeName(s.type) << ", default " << s.defaultValue;
          if (!s.unit.empty()) std::cout << " " << s.unit;
          std::cout << ") " << s.doc << "\n";
        }
      }
      if (!label->empty() && shown == 0) {
        std::cerr << "ves: no plugin labelled '" << *label << "' (ves plugins lists them)\n";
        return kBadInput;
      }
      return kOk;
    });
  });
}

}  // namespace ves::cli
