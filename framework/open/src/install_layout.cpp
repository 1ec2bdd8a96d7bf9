#include "ves/open/install_layout.h"

#include <system_error>

namespace ves::open {

std::filesystem::path executablePath() {
  std::error_code ec;
  auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : p;
}

std::filesystem::path installPrefix() { return executablePath().parent_path().parent_path(); }

std::filesystem::path shareDir() { return installPrefix() / "share" / "ves"; }

}  // namespace ves::open
