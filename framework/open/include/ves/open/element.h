#pragma once
// A parsed XML element: the neutral tree every VE-Open document is read into
// before it becomes a typed value object. Keeps source positions so later
// checks (plugin parameters, --set paths) can still point at file:line:col.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ves::open {

struct Element {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;  // document order
  std::vector<Element> children;
  std::string text;  // character data directly inside, whitespace-trimmed
  std::string source;  // file name or "<string>"
  int line = 0;
  int column = 0;
  // Attributes a command-line assignment changed, with the assignment as
  // written ("--set PATH=VALUE"): later checks blame it, not the file.
  std::vector<std::pair<std::string, std::string>> assignedBy;

  const std::string* attribute(std::string_view key) const;
  std::string attributeOr(std::string_view key, std::string_view fallback) const;
  void setAttribute(std::string_view key, std::string value);
  // The assignment that set `key`, or nullptr when it came from the document.
  const std::string* assignment(std::string_view key) const;
  bool removeAttribute(std::string_view key);

  const Element* child(std::string_view childName) const;
  Element* child(std::string_view childName);
  std::vector<const Element*> childrenNamed(std::string_view childName) const;

  // "file:line:col" of this element, for error messages.
  std::string where() const;

  // Structural equality: names, attributes, children, text. Positions ignored.
  bool sameContent(const Element& other) const;
};

}  // namespace ves::open
