#pragma once
// What every fuzz target shares: the schema-validating reader, made once, and
// the rule that a reader may refuse input only with DocumentError. Anything
// else that escapes (std::out_of_range from a stoi, say) reaches libFuzzer as
// an uncaught exception, i.e. a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "ves/open/document_error.h"
#include "ves/open/document_reader.h"

namespace ves::fuzz {

inline const open::DocumentReader& reader() {
  static const open::DocumentReader r(VES_FUZZ_SCHEMA);
  return r;
}

inline std::string_view text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// A property the code promises; a broken one is a finding.
inline void require(bool ok) {
  if (!ok) __builtin_trap();
}

}  // namespace ves::fuzz
