#pragma once
// Checks made on every output path before a run starts, so a mistake costs
// nothing: the folder must already exist (VES creates no folders a user did
// not ask for), and the path must not name a folder.
#include <filesystem>
#include <string>

namespace ves::cli {

// Throws open::DocumentError naming the option, e.g. "--snapshot out/x.png: ...".
void checkOutputFile(const std::string& option, const std::filesystem::path& file);

}  // namespace ves::cli
