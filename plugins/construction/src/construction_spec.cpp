#include "construction_spec.h"

#include <algorithm>
#include <optional>
#include <string_view>

#include "ves/open/document_error.h"
#include "ves/open/value_text.h"

namespace ves::plugins::construction {
namespace {

open::Origin originOf(const open::Element& e) { return {e.source, e.line, e.column}; }

open::DocumentError at(const open::Origin& o, const std::string& why) {
  return open::DocumentError(o.source, o.line, o.column, why);
}

// Exactly one element of this name (the schema cannot say so: world parts
// come in any order).
const open::Element& one(const open::Scenario& s, const char* name, const char* example) {
  const auto found = s.parts(name);
  if (found.empty())
    throw at(s.world.origin, std::string("the construction world needs a <") + name + "> element (e.g. " + example + ")");
  if (found.size() > 1) throw at(originOf(*found[1]), std::string("a second <") + name + ">: give only one");
  return *found[0];
}

double real(const open::Element& e, const char* key, double fallback) {
  const std::string* v = e.attribute(key);
  if (!v) return fallback;
  auto d = open::toDouble(*v);
  if (!d) throw at(originOf(e), std::string("attribute '") + key + "' of <" + e.name + "> is not a finite number: '" + *v + "'");
  return *d;
}

// A fault of the construction world's own: a chance, refused at <faults> otherwise.
double chance(const open::Scenario& s, std::string_view name) {
  const std::string* text = s.faults ? s.faults->worldFault(name) : nullptr;
  if (!text) return 0;
  const std::optional<double> v = open::toDouble(*text);
  if (!v || !(*v >= 0 && *v <= 1))
    throw at(s.faults->origin, "<faults " + std::string(name) + "> must be a chance from 0 to 1, got '" + *text + "'");
  return *v;
}

}  // namespace

double largestAgent(const open::Scenario& s) {
  double most = 0;
  for (const open::AgentSettings& g : s.groups) most = std::max(most, g.size);
  return most;
}

ConstructionSpec ConstructionSpec::fromScenario(const open::Scenario& s) {
  ConstructionSpec c;
  const open::Element& b = one(s, "blocks", "<blocks count=\"40\"/>");
  const std::string* count = b.attribute("count");
  auto n = count ? open::toInteger(*count) : std::nullopt;
  if (!n || *n < 0 || *n > 1'000'000)
    throw at(originOf(b), "attribute 'count' of <blocks> must be a whole number from 0 to 1000000");
  c.blocks.count = static_cast<int>(*n);
  c.blocks.size = real(b, "size", 1.0);
  c.blocks.mass = real(b, "mass", 1.0);
  c.blocks.friction = real(b, "friction", 0.5);
  c.blocks.restitution = real(b, "restitution", 0.0);

  const open::Element& sh = one(s, "shape", "<shape file=\"diamond.txt\"/>");
  c.shape.origin = originOf(sh);
  c.shape.file = sh.attributeOr("file", "");
  c.shape.seed = sh.attributeOr("seed", "");
  for (const open::Element* r : sh.childrenNamed("row")) c.shape.rows.push_back(r->text);

  c.structure = open::PluginUse::fromElement(one(s, "structure", "<structure plugin=\"communicating-blocks\"/>"));
  c.messageLoss = chance(s, "message-loss");
  c.misread = chance(s, "misread");
  return c;
}

}  // namespace ves::plugins::construction
