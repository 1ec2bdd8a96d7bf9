#pragma once
// Loads plugin modules (ves-*.so) from plugin directories only: the folders in
// VES_PLUGIN_PATH, in order, then the install prefix's lib/ves/plugins (the
// build tree has the same layout). Nothing is ever loaded from a path a
// document or a request names. A label met again in a later folder is taken
// from the first (a user's build ahead of the installed copy), with a one-line
// note on stderr; a module that is a symbolic link is loaded from its target.
#include <filesystem>
#include <vector>

#include "ves/plugin/registry.h"

namespace ves::plugin {

class Loader {
 public:
  explicit Loader(std::vector<std::filesystem::path> directories);
  static std::vector<std::filesystem::path> defaultDirectories();

  // Loads every module found; throws std::runtime_error naming the module and
  // the cause (dlerror text, ABI mismatch, a label twice in one folder).
  void loadAll(Registry& registry);
  void loadModule(const std::filesystem::path& module, Registry& registry);

  const std::vector<std::filesystem::path>& directories() const { return directories_; }

 private:
  std::vector<std::filesystem::path> directories_;
};

}  // namespace ves::plugin
