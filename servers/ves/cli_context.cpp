#include "cli_context.h"

namespace ves::cli {

const open::DocumentReader& CliContext::reader() {
  if (!reader_) reader_ = std::make_unique<open::DocumentReader>(open::defaultSchemaFile());
  return *reader_;
}

const plugin::Registry& CliContext::registry() {
  if (!registry_) {
    auto r = std::make_unique<plugin::Registry>();
    plugin::Loader(plugin::Loader::defaultDirectories()).loadAll(*r);
    registry_ = std::move(r);
  }
  return *registry_;
}

}  // namespace ves::cli
