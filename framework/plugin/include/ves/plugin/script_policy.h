#pragma once
// Which program files a run may read and execute. A scenario, a sweep or a
// checkpoint that names a script (a Python controller's) is a program: `ves
// run` runs the user's own files wherever they are, but a server runs only
// scripts under the folders it was started with, and `ves validate` compiles
// a script without running it. A plugin never opens a script itself: it asks
// its context's ScriptPolicy, which checks the name before anything is read.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ves/open/scenario.h"

namespace ves::plugin {

class Registry;

// A script a run read: where, and a digest of what it held.
struct ScriptUse {
  std::string path;  // absolute, without links or ".."
  std::string digest;
  bool operator==(const ScriptUse&) const = default;
};

class ScriptPolicy {
 public:
  // The user's own run: any file the scenario names.
  static ScriptPolicy anywhere();
  // A server's: only files under these folders (resolved as real paths).
  static ScriptPolicy within(const std::vector<std::filesystem::path>& folders);

  // Read and checked but never executed (ves validate, a server's checks).
  ScriptPolicy& compileOnly();
  // Only these files, unchanged: a checkpoint's scripts, as it was saved.
  ScriptPolicy& only(std::vector<ScriptUse> uses);

  struct Script {
    std::filesystem::path path;
    std::string source;
  };
  // The file `named` (relative to `directory`) if the policy allows it; a
  // refusal (std::runtime_error, one line) reads nothing of the file.
  Script read(const std::string& named, const std::filesystem::path& directory, std::string_view extension);

  bool executes() const { return executes_; }
  const std::vector<ScriptUse>& used() const { return used_; }

  static constexpr std::uintmax_t kLargestScript = 4u << 20;

 private:
  std::string folderList() const;  // for refusals
  std::optional<std::vector<std::filesystem::path>> folders_;  // none: anywhere
  std::optional<std::vector<ScriptUse>> only_;
  bool executes_ = true;
  std::vector<ScriptUse> used_;
};

// The values of every parameter declared as code (param::script) in the
// scenario, each as "where: value": two scenarios run the same scripts when
// these are equal. For refusing a client's set() or a sweep axis that would
// choose one.
std::vector<std::string> codeParameterValues(const open::Scenario& scenario, const Registry& registry);

}  // namespace ves::plugin
