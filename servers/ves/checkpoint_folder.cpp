#include "checkpoint_folder.h"

#include <cstdio>
#include <regex>
#include <system_error>

#include "ves/open/document_error.h"
#include "ves/open/document_reader.h"
#include "ves/open/output_target.h"
#include "ves/open/xml_writer.h"

namespace ves::cli {

namespace fs = std::filesystem;

bool CheckpointFolder::isCheckpointFile(const fs::path& p) {
  static const std::regex name("checkpoint-[0-9]{9,20}\\.xml");
  return std::regex_match(p.filename().string(), name);
}

CheckpointFolder::CheckpointFolder(fs::path dir) : dir_(std::move(dir)) {
  const std::string what = "--checkpoint " + dir_.string();
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(dir_, ec);
  if (fs::exists(st)) {
    if (!fs::is_directory(st)) throw open::DocumentError(what, "exists and is not a folder");
    for (const fs::directory_entry& e : fs::directory_iterator(dir_, ec))
      if (!e.is_regular_file() || !isCheckpointFile(e.path()))
        throw open::DocumentError(what, "holds " + e.path().filename().string() +
                                            ", which VES did not write; give a new folder or one with only checkpoint-*.xml files");
    if (ec) throw open::DocumentError(what, "cannot be read: " + ec.message());
    return;
  }
  if (!fs::create_directory(dir_, ec) || ec)
    throw open::DocumentError(what, "cannot be made: " + (ec ? ec.message() : std::string("a parent folder is missing")));
}

void CheckpointFolder::write(std::uint64_t frame, const open::Element& checkpoint) const {
  char name[48];
  std::snprintf(name, sizeof name, "checkpoint-%09llu.xml", static_cast<unsigned long long>(frame));
  const std::string xml = open::toXml(checkpoint);
  // Never write what --restore would refuse to read.
  if (xml.size() > open::DocumentReader::kCheckpointSizeLimit)
    throw open::DocumentError("--checkpoint " + dir_.string(), "a checkpoint of this world would be " + std::to_string(xml.size()) +
                                                               " bytes, over the " + std::to_string(open::DocumentReader::kCheckpointSizeLimit) +
                                                               " bytes --restore reads");
  open::OutputStream out("--checkpoint", dir_ / name, open::isCheckpointDocument());
  out.stream() << xml;
  out.commit();
}

}  // namespace ves::cli
