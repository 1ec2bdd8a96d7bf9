#include "ves/open/install_layout.h"

#include <dlfcn.h>

#include <system_error>

namespace ves::open {

std::filesystem::path executablePath() {
  std::error_code ec;
  auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : p;
}

// The prefix is the folder above the one this library lives in (<prefix>/lib),
// not above the executable: a Python interpreter loading the ves module is
// /usr/bin/python3, but libves_open is still VES's own.
std::filesystem::path installPrefix() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&installPrefix), &info) && info.dli_fname && *info.dli_fname) {
    std::error_code ec;
    const auto lib = std::filesystem::canonical(info.dli_fname, ec);
    if (!ec && lib.filename().string().starts_with("libves_open")) return lib.parent_path().parent_path();
  }
  return executablePath().parent_path().parent_path();
}

std::filesystem::path shareDir() { return installPrefix() / "share" / "ves"; }

}  // namespace ves::open
