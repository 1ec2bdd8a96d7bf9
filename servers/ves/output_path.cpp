#include "output_path.h"

#include "ves/open/document_error.h"

namespace ves::cli {

void checkOutputFile(const std::string& option, const std::filesystem::path& file) {
  namespace fs = std::filesystem;
  const std::string where = option + " " + file.string();
  std::error_code ec;
  if (file.empty() || !file.has_filename()) throw open::DocumentError(where, "expected a file name, not a folder");
  if (fs::is_directory(file, ec)) throw open::DocumentError(where, "is a folder, not a file");
  const fs::path parent = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  if (!fs::is_directory(parent, ec)) throw open::DocumentError(where, "folder '" + parent.string() + "' does not exist");
}

}  // namespace ves::cli
