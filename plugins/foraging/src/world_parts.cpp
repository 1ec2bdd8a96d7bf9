#include "world_parts.h"

#include <sstream>

#include "ves/open/document_error.h"
#include "ves/open/value_text.h"
#include "ves/open/xml_writer.h"

namespace ves::plugins::foraging {
namespace {

[[noreturn]] void fail(const open::Element& e, const std::string& why) {
  throw open::DocumentError(e.source, e.line, e.column, "<" + e.name + ">: " + why);
}

double number(const open::Element& e, std::string_view name, double fallback) {
  const std::string* v = e.attribute(name);
  if (!v) return fallback;
  const std::optional<double> d = open::toDouble(*v);
  if (!d) fail(e, std::string(name) + " must be a number, got '" + *v + "'");
  return *d;
}

// A value of a bounded count or amount, refused with the reason beyond it.
double bounded(const open::Element& e, std::string_view name, double fallback, double most, const std::string& why) {
  const double v = number(e, name, fallback);
  if (v < 0 || v > most)
    fail(e, std::string(name) + " is " + open::formatDouble(v) + "; it takes 0 to " + open::formatDouble(most) + " (" + why + ")");
  return v;
}

Region region(const open::Element& e, const Region& arena) {
  const std::string* v = e.attribute("region");
  if (!v) fail(e, "needs region=\"x0 y0 x1 y1\"");
  std::istringstream in(*v);
  Region r;
  std::string extra;
  if (!(in >> r.x0 >> r.y0 >> r.x1 >> r.y1) || (in >> extra)) fail(e, "region must be four numbers x0 y0 x1 y1, got '" + *v + "'");
  if (r.x0 > r.x1 || r.y0 > r.y1) fail(e, "region '" + *v + "' is inverted (x0 <= x1 and y0 <= y1)");
  if (r.x0 < arena.x0 || r.y0 < arena.y0 || r.x1 > arena.x1 || r.y1 > arena.y1)
    fail(e, "region '" + *v + "' is not inside the arena (" + open::formatDouble(arena.x0) + " " + open::formatDouble(arena.y0) + " " +
                open::formatDouble(arena.x1) + " " + open::formatDouble(arena.y1) + ")");
  return r;
}

core::Colour colour(const open::Element& e) {
  const std::string name = e.attributeOr("colour", "yellow");
  if (name == "yellow") return {1, 0.85f, 0.1f, 1};
  if (name == "red") return {1, 0.15f, 0.1f, 1};
  if (name == "green") return {0.1f, 0.8f, 0.2f, 1};
  if (name == "blue") return {0.15f, 0.35f, 1, 1};
  if (name == "white") return {1, 1, 1, 1};
  fail(e, "colour must be yellow, red, green, blue or white, got '" + name + "'");
}

}  // namespace

WorldParts readParts(const open::Scenario& s, const Region& arena) {
  WorldParts out;
  const auto nests = s.parts("nest"), foods = s.parts("food");
  const open::Origin& w = s.world.origin;
  if (nests.size() != 1 || foods.size() != 1)
    throw open::DocumentError(w.source, w.line, w.column,
                              "world 'foraging' needs one <nest region=\"...\"/> and one <food region=\"...\"/> (it has " +
                                  std::to_string(nests.size()) + " and " + std::to_string(foods.size()) + ")");
  const open::Element& nest = *nests[0];
  out.nest = region(nest, arena);
  out.nestGrey = number(nest, "grey", out.nestGrey);
  const open::Element& food = *foods[0];
  out.food.region = region(food, arena);
  out.food.items = static_cast<int>(bounded(food, "items", 15, kMostItems, "every item is drawn in pictures and kept in checkpoints"));
  out.food.radius = number(food, "radius", 0.1);
  const std::string energyWhy = "the energy stays exact in 64 bits over any run";
  out.food.energyPerItem = static_cast<std::int64_t>(bounded(food, "energy-per-item", 1000, kMostEnergy, energyWhy));
  out.food.energyPerWalkingRobot = static_cast<std::int64_t>(bounded(food, "energy-per-walking-robot", 1, kMostEnergy, energyWhy));
  const auto lights = s.parts("light");
  if (lights.size() > kMostLights)
    fail(*lights[kMostLights], "a world has at most " + std::to_string(kMostLights) + " lights (every light sensor sums each one every frame)");
  for (const open::Element* l : lights) {
    Light light{number(*l, "x", 0), number(*l, "y", 0), number(*l, "z", 1), number(*l, "intensity", 3), colour(*l)};
    out.lights.push_back(light);
  }
  return out;
}

}  // namespace ves::plugins::foraging
