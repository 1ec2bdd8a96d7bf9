#pragma once
#include <string>

namespace ves::open {

// Where a value came from in its document. Never part of a value's identity:
// two values equal in content compare equal wherever they were read.
struct Origin {
  std::string source;
  int line = 0;
  int column = 0;

  std::string where() const {
    return (source.empty() ? std::string("<document>") : source) + ":" + std::to_string(line) + ":" +
           std::to_string(column);
  }
  bool operator==(const Origin&) const { return true; }
};

}  // namespace ves::open
