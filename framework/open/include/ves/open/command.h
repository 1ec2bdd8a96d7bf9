#pragma once
// <command>: the VE-Open request — a name and typed data-value pairs. The only
// payload besides whole documents that crosses process boundaries.
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "ves/open/element.h"

namespace ves::open {

inline bool operator==(const Element& a, const Element& b) { return a.sameContent(b); }

using DataValue = std::variant<double, std::int64_t, std::string, bool, Element>;

struct DataValuePair {
  std::string name;
  DataValue value;
  bool operator==(const DataValuePair&) const = default;
};

struct Command {
  std::string name;
  std::vector<DataValuePair> data;

  const DataValue* find(std::string_view key) const;
  Command& add(std::string key, DataValue value);

  static Command fromElement(const Element& root);
  Element toElement() const;
  bool operator==(const Command&) const = default;
};

}  // namespace ves::open
