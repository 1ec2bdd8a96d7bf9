#pragma once
// Where VES's own files are, relative to the running executable. The build tree
// mirrors an install prefix (bin/, lib/ves/plugins/, share/ves/), so the same
// rule serves both and an installed tree can be moved anywhere.
#include <filesystem>

namespace ves::open {

std::filesystem::path executablePath();
std::filesystem::path installPrefix();  // the folder above bin/
std::filesystem::path shareDir();       // <prefix>/share/ves

}  // namespace ves::open
