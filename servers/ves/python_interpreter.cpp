#include "python_interpreter.h"

#include <cstdlib>

#include "ves/open/install_layout.h"

namespace ves::cli {

namespace fs = std::filesystem;

std::string pythonInterpreter() {
  if (const char* p = std::getenv("VES_PYTHON")) return p;
  return fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

fs::path vesModuleDir() {
  const fs::path prefix = open::installPrefix();
  const fs::path built = prefix / "python";
  return fs::exists(built) ? built : prefix / "lib" / "python3" / "dist-packages";
}

}  // namespace ves::cli
