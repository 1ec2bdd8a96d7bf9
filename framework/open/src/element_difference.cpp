#include "ves/open/element_difference.h"

#include <algorithm>

namespace ves::open {
namespace {

std::string step(const Element& e) {
  const std::string* label = e.attribute("label");
  return e.name + (label ? "[" + *label + "]" : "");
}

std::optional<ElementDifference> walk(const Element& a, const Element& b, const std::string& at) {
  auto join = [&](const std::string& s) { return at.empty() ? s : at + "." + s; };
  for (const auto& [k, v] : a.attributes) {
    const std::string* w = b.attribute(k);
    if (!w || *w != v) return ElementDifference{join(k), v, w ? *w : "(none)"};
  }
  for (const auto& [k, w] : b.attributes)
    if (!a.attribute(k)) return ElementDifference{join(k), "(none)", w};
  if (a.text != b.text) return ElementDifference{at.empty() ? a.name : at, a.text, b.text};
  const std::size_t n = std::min(a.children.size(), b.children.size());
  for (std::size_t i = 0; i < n; ++i) {
    const Element& x = a.children[i];
    const Element& y = b.children[i];
    if (step(x) != step(y)) return ElementDifference{join(step(x)), "<" + step(x) + ">", "<" + step(y) + ">"};
    if (auto d = walk(x, y, join(step(x)))) return d;
  }
  if (a.children.size() != b.children.size()) {
    const bool moreLeft = a.children.size() > b.children.size();
    const Element& extra = moreLeft ? a.children[n] : b.children[n];
    return ElementDifference{join(step(extra)), moreLeft ? "<" + step(extra) + ">" : "(none)", moreLeft ? "(none)" : "<" + step(extra) + ">"};
  }
  return std::nullopt;
}

}  // namespace

std::optional<ElementDifference> firstDifference(const Element& left, const Element& right) {
  return walk(left, right, "");
}

}  // namespace ves::open
