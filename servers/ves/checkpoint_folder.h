#pragma once
// Where `ves run --checkpoint-every N --checkpoint DIR` writes: DIR is made if
// new; if it exists it may hold only VES's own checkpoint-*.xml files (so a
// restored run can go on checkpointing into it). Each checkpoint appears
// only when complete; those written stay if the run later fails: that is
// what they are for.
#include <cstdint>
#include <filesystem>

#include "ves/open/element.h"

namespace ves::cli {

class CheckpointFolder {
 public:
  explicit CheckpointFolder(std::filesystem::path dir);  // throws open::DocumentError (exit 2)
  void write(std::uint64_t frame, const open::Element& checkpoint) const;
  static bool isCheckpointFile(const std::filesystem::path& p);

 private:
  std::filesystem::path dir_;
};

}  // namespace ves::cli
