#include "ves/open/element.h"

#include <algorithm>

namespace ves::open {

const std::string* Element::attribute(std::string_view key) const {
  for (const auto& [k, v] : attributes)
    if (k == key) return &v;
  return nullptr;
}

std::string Element::attributeOr(std::string_view key, std::string_view fallback) const {
  const std::string* v = attribute(key);
  return v ? *v : std::string(fallback);
}

void Element::setAttribute(std::string_view key, std::string value) {
  for (auto& [k, v] : attributes)
    if (k == key) {
      v = std::move(value);
      return;
    }
  attributes.emplace_back(std::string(key), std::move(value));
}

const std::string* Element::assignment(std::string_view key) const {
  for (const auto& [k, v] : assignedBy)
    if (k == key) return &v;
  return nullptr;
}

bool Element::removeAttribute(std::string_view key) {
  auto it = std::find_if(attributes.begin(), attributes.end(),
                         [&](const auto& kv) { return kv.first == key; });
  if (it == attributes.end()) return false;
  attributes.erase(it);
  return true;
}

const Element* Element::child(std::string_view childName) const {
  for (const Element& c : children)
    if (c.name == childName) return &c;
  return nullptr;
}

Element* Element::child(std::string_view childName) {
  for (Element& c : children)
    if (c.name == childName) return &c;
  return nullptr;
}

std::vector<const Element*> Element::childrenNamed(std::string_view childName) const {
  std::vector<const Element*> out;
  for (const Element& c : children)
    if (c.name == childName) out.push_back(&c);
  return out;
}

std::string Element::where() const {
  return (source.empty() ? std::string("<document>") : source) + ":" + std::to_string(line) + ":" +
         std::to_string(column);
}

bool Element::sameContent(const Element& other) const {
  if (name != other.name || text != other.text || attributes.size() != other.attributes.size() ||
      children.size() != other.children.size())
    return false;
  for (const auto& [k, v] : attributes) {
    const std::string* o = other.attribute(k);
    if (!o || *o != v) return false;
  }
  for (std::size_t i = 0; i < children.size(); ++i)
    if (!children[i].sameContent(other.children[i])) return false;
  return true;
}

}  // namespace ves::open
