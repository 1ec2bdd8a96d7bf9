#include "ves/open/scenario_loader.h"

#include <algorithm>

#include "ves/open/document_error.h"
#include "ves/open/parameter_path.h"
#include "ves/open/xml_writer.h"

namespace ves::open {
namespace {

std::string siblingsHint(const Element& root, const ParameterPath& path) {
  // Walk as far as the path matches and list what is there instead.
  const Element* at = &root;
  std::string prefix;
  for (const PathStep& step : path.elements) {
    const Element* next = nullptr;
    for (const Element& c : at->children)
      if (c.name == step.element && (step.label.empty() || identity(c) == step.label)) {
        next = &c;
        break;
      }
    if (!next) {
      std::string have;
      for (const Element& c : at->children) {
        std::string n = c.name;
        if (const std::string id = identity(c); !id.empty()) n += "[" + id + "]";
        if (have.find(n) == std::string::npos) have += (have.empty() ? "" : ", ") + n;
      }
      const std::string key = step.element == "agents" ? " name=\"" : " label=\"";  // groups have names
      return "no <" + step.element + (step.label.empty() ? "" : key + step.label + "\"") + "> under " +
             (prefix.empty() ? "<" + root.name + ">" : prefix) + "; there: " + (have.empty() ? "nothing" : have);
    }
    prefix += (prefix.empty() ? "" : ".") + step.element + (step.label.empty() ? "" : "[" + step.label + "]");
    at = next;
  }
  // Found all the way: a step without a [label] matched several elements.
  at = &root;
  for (const PathStep& step : path.elements) {
    std::string names;
    int matches = 0;
    const Element* next = nullptr;
    for (const Element& c : at->children)
      if (c.name == step.element && (step.label.empty() || identity(c) == step.label)) {
        if (!next) next = &c;
        ++matches;
        names += (names.empty() ? "" : ", ") + step.element + "[" + identity(c) + "]";
      }
    if (step.label.empty() && matches > 1)
      return "there are " + std::to_string(matches) + " <" + step.element + "> elements: name one, " + names;
    at = next;
  }
  return "the path is ambiguous: give the element's [label]";
}

}  // namespace

void applyAssignment(const DocumentReader& reader, Element& root, const std::string& assignment) {
  const std::string where = "--set " + assignment;
  auto [path, value] = parseAssignment(assignment);
  Element* target = findElement(root, path);
  if (!target) throw DocumentError(where, siblingsHint(root, path));
  // Labels are what other elements refer to; a plugin may be swapped (its
  // parameters are checked against the new plugin's when the run is built).
  if (path.attribute == "label") throw DocumentError(where, "'label' cannot be changed with --set");
  Element changed = root;
  findElement(changed, path)->setAttribute(path.attribute, value);
  try {
    reader.recheck(changed, where);
  } catch (const DocumentError& e) {
    throw DocumentError(where, e.message());
  }
  target->setAttribute(path.attribute, value);
  const std::string attribute = path.attribute;  // clang: no structured bindings in lambdas before C++20's fix
  std::erase_if(target->assignedBy, [&](const auto& kv) { return kv.first == attribute; });
  target->assignedBy.emplace_back(path.attribute, where);
}

Scenario loadScenario(const DocumentReader& reader, const std::filesystem::path& file,
                      const std::vector<std::string>& assignments) {
  Element root = reader.readFile(file, "scenario");
  for (const std::string& a : assignments) applyAssignment(reader, root, a);
  return Scenario::fromElement(root);
}

}  // namespace ves::open
