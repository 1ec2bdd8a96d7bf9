#pragma once
// What every subcommand needs, made on first use: the document reader (with
// the schemas) and the plugin registry (with every module loaded).
#include <memory>

#include "ves/open/document_reader.h"
#include "ves/plugin/loader.h"
#include "ves/plugin/registry.h"

namespace ves::cli {

// Exit codes of the ves command.
inline constexpr int kOk = 0, kFailure = 1, kBadInput = 2;

class CliContext {
 public:
  const open::DocumentReader& reader();
  const plugin::Registry& registry();

 private:
  std::unique_ptr<open::DocumentReader> reader_;
  std::unique_ptr<plugin::Registry> registry_;
};

}  // namespace ves::cli
