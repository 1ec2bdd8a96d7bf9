#include "ves/open/parameter_path.h"

#include "ves/open/document_error.h"

namespace ves::open {
namespace {
bool nameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
         c == '_';
}
}  // namespace

std::string identity(const Element& e) {
  if (const std::string* l = e.attribute("label")) return *l;
  return e.attributeOr("name", "");
}

ParameterPath ParameterPath::parse(std::string_view text) {
  ParameterPath path;
  path.text = std::string(text);
  auto fail = [&](const std::string& why) {
    return DocumentError("parameter '" + path.text + "'", why);
  };
  std::vector<PathStep> steps;
  std::size_t i = 0;
  while (true) {
    PathStep step;
    while (i < text.size() && nameChar(text[i])) step.element += text[i++];
    if (step.element.empty()) throw fail("expected an element or attribute name at position " + std::to_string(i + 1));
    if (i < text.size() && text[i] == '[') {
      ++i;
      while (i < text.size() && text[i] != ']') step.label += text[i++];
      if (i == text.size() || step.label.empty()) throw fail("unterminated or empty [label]");
      ++i;
    }
    steps.push_back(std::move(step));
    if (i == text.size()) break;
    if (text[i] != '.') throw fail(std::string("unexpected '") + text[i] + "'");
    ++i;
  }
  if (steps.size() < 2) throw fail("a path names an element and an attribute, e.g. agents.count");
  if (!steps.back().label.empty()) throw fail("the last part names an attribute and takes no [label]");
  path.attribute = steps.back().element;
  steps.pop_back();
  path.elements = std::move(steps);
  return path;
}

const Element* findElement(const Element& root, const ParameterPath& path) {
  const Element* at = &root;
  for (const PathStep& step : path.elements) {
    const Element* next = nullptr;
    int matches = 0;
    for (const Element& c : at->children) {
      if (c.name != step.element) continue;
      if (!step.label.empty() && identity(c) != step.label) continue;
      if (!next) next = &c;
      ++matches;
    }
    // Without a label the path must be unambiguous.
    if (!next || (step.label.empty() && matches > 1)) return nullptr;
    at = next;
  }
  return at;
}

Element* findElement(Element& root, const ParameterPath& path) {
  return const_cast<Element*>(findElement(static_cast<const Element&>(root), path));
}

std::pair<ParameterPath, std::string> parseAssignment(std::string_view text) {
  auto eq = text.find('=');
  if (eq == std::string_view::npos)
    throw DocumentError("--set " + std::string(text), "expected PATH=VALUE");
  return {ParameterPath::parse(text.substr(0, eq)), std::string(text.substr(eq + 1))};
}

}  // namespace ves::open
