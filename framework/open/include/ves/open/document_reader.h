#pragma once
// Reads VE-Open documents with XSD validation always on. The schemas are VES's
// own (xml/schema, loaded once from the build or install tree); a document's
// schemaLocation, DOCTYPE, external entities and entity expansion are refused.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ves/open/document_error.h"
#include "ves/open/element.h"

namespace ves::open {

class DocumentReader {
 public:
  static constexpr std::size_t kDefaultSizeLimit = 8u << 20;  // 8 MiB
  // A checkpoint grows with its world (~14 kB an agent; checkpoints are for
  // worlds of up to 8,192 bodies): large enough for any of them.
  static constexpr std::size_t kCheckpointSizeLimit = 256u << 20;

  // schemaFile is the root schema (ves.xsd) that includes all document types.
  explicit DocumentReader(const std::filesystem::path& schemaFile,
                          std::size_t sizeLimit = kDefaultSizeLimit);
  ~DocumentReader();
  DocumentReader(const DocumentReader&) = delete;
  DocumentReader& operator=(const DocumentReader&) = delete;

  // Throws DocumentError. expectedRoot, if not empty, must name the root element.
  Element readFile(const std::filesystem::path& file, std::string_view expectedRoot = {}) const;
  Element readString(std::string_view text, std::string_view sourceName,
                     std::string_view expectedRoot = {}) const;
  // A tree this reader gave, edited (a --set), checked against the schema
  // again. Not held to the size limit: the limit bounds what comes in, and
  // VES's own writing of a document may be longer than the file it came from.
  void recheck(const Element& tree, std::string_view sourceName) const;

  // Every fault found, in file order, up to `limit` (a schema error lets the
  // parse go on to the next; a fault of form ends it). Empty when the document
  // is valid; then *root, if given, receives its tree.
  std::vector<DocumentError> allErrors(std::string_view text, std::string_view sourceName, std::string_view expectedRoot,
                                       std::size_t limit, Element* root = nullptr) const;
  // The same for a file; a folder, an unreadable or an over-size file throws
  // DocumentError first, as readFile does.
  std::vector<DocumentError> allErrorsInFile(const std::filesystem::path& file, std::size_t limit, Element* root = nullptr) const;

  std::size_t sizeLimit() const { return sizeLimit_; }
  // The limit for a document of this root (checkpoints may be larger).
  std::size_t sizeLimitFor(std::string_view root) const {
    return root == "checkpoint" && sizeLimit_ == kDefaultSizeLimit ? kCheckpointSizeLimit : sizeLimit_;
  }

 private:
  // A file's whole text, after readFile's checks (folder, readable, size).
  std::string fileText(const std::filesystem::path& file, std::string_view expectedRoot) const;
  Element parse(std::string_view text, const std::string& source, std::string_view expectedRoot, std::size_t collectLimit,
                std::vector<DocumentError>* collected, bool bounded = true) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::size_t sizeLimit_;
};

// The schema file shipped with VES, found relative to VES's own libraries
// (<prefix>/share/ves/schema/ves.xsd), or VES_SCHEMA_DIR when set.
std::filesystem::path defaultSchemaFile();

// A whole file as text, unparsed (a document to send on as it is); throws
// DocumentError naming the file when it cannot be read.
std::string readTextFile(const std::filesystem::path& file);

}  // namespace ves::open
