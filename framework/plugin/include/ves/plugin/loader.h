#pragma once
// Loads plugin modules (ves-*.so) from plugin directories only: the install
// prefix's lib/ves/plugins (the build tree has the same layout) and the
// folders in VES_PLUGIN_PATH. Nothing is ever loaded from a path a document or
// a request names.
#include <filesystem>
#include <vector>

#include "ves/plugin/registry.h"

namespace ves::plugin {

class Loader {
 public:
  explicit Loader(std::vector<std::filesystem::path> directories);
  static std::vector<std::filesystem::path> defaultDirectories();

  // Loads every module found; throws std::runtime_error naming the module and
  // the cause (dlerror text, ABI mismatch, duplicate label).
  void loadAll(Registry& registry);
  void loadModule(const std::filesystem::path& module, Registry& registry);

  const std::vector<std::filesystem::path>& directories() const { return directories_; }

 private:
  std::vector<std::filesystem::path> directories_;
};

}  // namespace ves::plugin
