#include "ves/plugin/script_policy.h"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "ves/core/rng.h"
#include "ves/plugin/registry.h"

namespace fs = std::filesystem;

namespace ves::plugin {

ScriptPolicy ScriptPolicy::anywhere() { return {}; }

ScriptPolicy ScriptPolicy::within(const std::vector<fs::path>& folders) {
  ScriptPolicy p;
  p.folders_.emplace();
  for (const fs::path& f : folders) {
    std::error_code ec;
    const fs::path real = fs::weakly_canonical(fs::absolute(f), ec);
    if (!ec) p.folders_->push_back(real);
  }
  return p;
}

ScriptPolicy& ScriptPolicy::compileOnly() {
  executes_ = false;
  return *this;
}

ScriptPolicy& ScriptPolicy::only(std::vector<ScriptUse> uses) {
  only_ = std::move(uses);
  return *this;
}

std::string ScriptPolicy::folderList() const {
  std::string s;
  for (const fs::path& f : *folders_) s += (s.empty() ? "" : ", ") + f.string();
  return s;
}

namespace {
// Whether `path` lies in `folder` (both real paths): component by component,
// so /a/bc is not inside /a/b.
bool inside(const fs::path& path, const fs::path& folder) {
  auto p = path.begin();
  for (auto f = folder.begin(); f != folder.end(); ++f, ++p) {
    if (f->empty()) continue;  // a trailing separator
    if (p == path.end() || *p != *f) return false;
  }
  return true;
}
}  // namespace

ScriptPolicy::Script ScriptPolicy::read(const std::string& named, const fs::path& directory, std::string_view extension) {
  if (named.empty()) throw std::runtime_error("no script named");
  fs::path file(named);
  if (file.is_relative() && !directory.empty()) file = directory / file;
  file = fs::absolute(file).lexically_normal();
  const std::string ext(extension);
  if (file.extension() != ext)
    throw std::runtime_error("script '" + named + "' is not a " + ext + " file; only " + ext + " files run as scripts");
  std::error_code ec;
  if (!fs::exists(file, ec)) throw std::runtime_error("script '" + named + "' not found (looked for " + file.string() + ")");
  // The real file: links and ".." cannot lead out of an allowed folder.
  const fs::path real = fs::canonical(file, ec);
  if (ec) throw std::runtime_error("script '" + named + "': " + ec.message());
  if (folders_) {
    bool allowed = false;
    for (const fs::path& f : *folders_) allowed = allowed || inside(real, f);
    if (!allowed)
      throw std::runtime_error("script '" + named + "' (" + real.string() + ") is not in a folder this server runs scripts from (" +
                               folderList() + "); start it with --scripts DIR to allow one");
  }
  if (real.extension() != ext)
    throw std::runtime_error("script '" + named + "' leads to " + real.string() + ", not a " + ext + " file");
  if (!fs::is_regular_file(real, ec)) throw std::runtime_error("script '" + named + "' is not a file");
  if (const std::uintmax_t size = fs::file_size(real, ec); !ec && size > kLargestScript)
    throw std::runtime_error("script '" + named + "' is " + std::to_string(size) + " bytes; scripts may have at most " +
                             std::to_string(kLargestScript));
  const ScriptUse* saved = nullptr;
  if (only_) {
    for (const ScriptUse& u : *only_)
      if (u.path == real.string()) saved = &u;
    if (!saved) throw std::runtime_error("script '" + named + "' (" + real.string() + ") is not one the checkpoint was saved with");
  }
  std::ifstream in(real, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw std::runtime_error("script '" + named + "' could not be read");
  ScriptUse use{real.string(), std::to_string(core::hashString(text.str()))};
  if (saved && saved->digest != use.digest) throw std::runtime_error("script " + use.path + " has changed since the checkpoint was saved");
  bool seen = false;
  for (const ScriptUse& u : used_) seen = seen || u == use;
  if (!seen) used_.push_back(use);
  return {real, text.str()};
}

namespace {
void addCode(std::vector<std::string>& out, const std::string& where, const open::PluginUse& use, const Registry& registry) {
  const PluginInfo* info = registry.forElement(use.element, use.plugin);
  if (!info) return;
  for (const ParamSpec& spec : info->params)
    if (spec.code) {
      const std::string* v = use.parameter(spec.name);
      out.push_back(where + "." + spec.name + ": " + (v ? *v : spec.defaultValue));
    }
}
}  // namespace

std::vector<std::string> codeParameterValues(const open::Scenario& scenario, const Registry& registry) {
  std::vector<std::string> out;
  addCode(out, "world", scenario.world, registry);
  for (std::size_t g = 0; g < scenario.groups.size(); ++g) {
    const open::AgentSettings& a = scenario.groups[g];
    const std::string where = "agents " + std::to_string(g) + " ";
    std::vector<const open::PluginUse*> uses{&a.controller};
    if (a.avoidance) uses.push_back(&*a.avoidance);
    for (const auto* list : {&a.sensors, &a.actuators})
      for (const open::PluginUse& u : *list) uses.push_back(&u);
    for (const open::PluginUse* u : uses) addCode(out, where + u->element + " " + u->label, *u, registry);
    // A <vary> may name another script for some agents.
    for (const open::AgentVariation& v : a.variations)
      for (const open::PluginUse* u : uses) {
        const PluginInfo* info = v.targets(*u) ? registry.forElement(u->element, u->plugin) : nullptr;
        if (!info) continue;
        for (const ParamSpec& spec : info->params)
          if (spec.code && spec.name == v.parameter)
            out.push_back(where + "vary " + std::to_string(v.first) + "-" + std::to_string(v.last) + " " + v.element + " " + v.label +
                          "." + v.parameter + ": " + v.value);
      }
  }
  return out;
}

}  // namespace ves::plugin
