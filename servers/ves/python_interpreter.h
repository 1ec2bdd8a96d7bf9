#pragma once
// The Python that VES's own scripts run in (the report's plots, the web view):
// Debian's, which python3-matplotlib, -scipy and -aiohttp are installed for,
// unless VES_PYTHON names another.
#include <filesystem>
#include <string>

namespace ves::cli {

std::string pythonInterpreter();
// The folder holding the `ves` module: build/python in a build tree,
// <prefix>/lib/python3/dist-packages when installed.
std::filesystem::path vesModuleDir();

}  // namespace ves::cli
