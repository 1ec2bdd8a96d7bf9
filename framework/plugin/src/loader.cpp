#include "ves/plugin/loader.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "ves/open/install_layout.h"
#include "ves/plugin/abi.h"
#include "ves/plugin/kind.h"

namespace ves::plugin {

Loader::Loader(std::vector<std::filesystem::path> directories) : directories_(std::move(directories)) {}

std::vector<std::filesystem::path> Loader::defaultDirectories() {
  std::vector<std::filesystem::path> dirs;
  if (const char* env = std::getenv("VES_PLUGIN_PATH"); env && *env) {
    std::stringstream ss(env);
    std::string part;
    while (std::getline(ss, part, ':'))
      if (!part.empty()) dirs.emplace_back(part);
  }
  dirs.push_back(open::installPrefix() / "lib" / "ves" / "plugins");
  return dirs;
}

void Loader::loadAll(Registry& registry) {
  std::vector<std::filesystem::path> modules;
  std::vector<std::string> searched;
  std::vector<std::filesystem::path> seen;  // each folder once, however often it is named
  for (const auto& dir : directories_) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) continue;
    const auto real = std::filesystem::weakly_canonical(dir, ec);
    if (std::find(seen.begin(), seen.end(), real) != seen.end()) continue;
    seen.push_back(real);
    searched.push_back(dir.string());
    std::vector<std::filesystem::path> here;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
      const auto name = entry.path().filename().string();
      if (entry.is_regular_file() && name.rfind("ves-", 0) == 0 && entry.path().extension() == ".so")
        here.push_back(entry.path());
    }
    std::sort(here.begin(), here.end());  // deterministic registration order
    modules.insert(modules.end(), here.begin(), here.end());
  }
  registry.setSearched(searched);
  std::vector<std::filesystem::path> loaded;
  for (const auto& m : modules) {
    std::error_code ec;
    const auto target = std::filesystem::weakly_canonical(m, ec);
    if (std::find(loaded.begin(), loaded.end(), target) != loaded.end()) continue;  // a link to a module already in
    loaded.push_back(target);
    loadModule(m, registry);
  }
}

void Loader::loadModule(const std::filesystem::path& module, Registry& registry) {
  std::error_code ec;
  // The module's own folder must be a plugin folder; a link there may point anywhere.
  const auto folder = std::filesystem::weakly_canonical(module.parent_path().empty() ? "." : module.parent_path(), ec);
  const auto canonical = std::filesystem::weakly_canonical(module, ec);
  bool inside = false;
  for (const auto& dir : directories_) {
    auto d = std::filesystem::weakly_canonical(dir, ec);
    if (folder == d) inside = true;
  }
  if (!inside) throw std::runtime_error(module.string() + ": not in a plugin directory; refused");

  void* handle = dlopen(canonical.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw std::runtime_error(module.string() + ": cannot load: " + dlerror());
  using AbiFn = int (*)();
  using RegisterFn = void (*)(Registry&, const char*);
  auto abi = reinterpret_cast<AbiFn>(dlsym(handle, "ves_plugin_abi"));
  auto reg = reinterpret_cast<RegisterFn>(dlsym(handle, "ves_plugin_register"));
  if (!abi || !reg) {
    dlclose(handle);
    throw std::runtime_error(module.string() + ": not a VES plugin module (no ves_plugin_abi / ves_plugin_register)");
  }
  auto mismatch = [&](int v) {
    return std::runtime_error(module.string() + ": built for plugin ABI " + std::to_string(v) + ", but this VES uses ABI " +
                              std::to_string(VES_PLUGIN_ABI) + "; rebuild the plugin against this SDK");
  };
  if (int v = abi(); v != VES_PLUGIN_ABI) {
    dlclose(handle);
    throw mismatch(v);
  }
  // Kept open for the life of the process: factories and vtables live there.
  Registry found;
  reg(found, module.c_str());
  for (const PluginInfo* p : found.all())
    if (p->abi != VES_PLUGIN_ABI) throw mismatch(p->abi);
  std::string shadowed, by;
  for (const PluginInfo* p : found.all()) {
    // A label met again in a later folder gives way to the first; twice in one
    // folder is a packaging mistake, refused by the registry (naming both).
    const PluginInfo* first = registry.find(p->kind, p->label);
    if (first && !first->module.empty() &&
        std::filesystem::weakly_canonical(std::filesystem::path(first->module).parent_path(), ec) != folder) {
      shadowed += (shadowed.empty() ? "" : ", ") + p->kindWord() + " " + p->label;
      by = first->module;
      continue;
    }
    registry.add(*p);
  }
  if (!shadowed.empty())
    std::fprintf(stderr, "ves: note: %s: %s taken from %s, found first\n", module.c_str(), shadowed.c_str(), by.c_str());
}

}  // namespace ves::plugin
