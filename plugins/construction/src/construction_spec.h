#pragma once
// The construction world's own scenario elements (xml/schema/worlds/construction.xsd),
// read from the scenario's world parts: exactly one <blocks>, one <shape>, one
// <structure>, each error naming the file, line and column.
#include <filesystem>
#include <string>
#include <vector>

#include "ves/open/origin.h"
#include "ves/construction/shape.h"
#include "ves/open/scenario.h"

namespace ves::plugins::construction {
namespace vc = ves::construction;

struct BlockSettings {
  int count = 0;
  double size = 1.0;
  double mass = 1.0;
  double friction = 0.5;
  double restitution = 0.0;
};

struct ShapeSpec {
  std::vector<std::string> rows;  // top row first: '#' filled, 'S' seed, '.' empty
  std::string file;               // or a file in share/shapes (or relative to the scenario)
  std::string seed;               // "column,row" of the seed cell, overriding an 'S'
  open::Origin origin;
};

struct ConstructionSpec {
  BlockSettings blocks;
  ShapeSpec shape;
  open::PluginUse structure;
  // Its own faults (<faults message-loss misread>): chances.
  double messageLoss = 0, misread = 0;

  static ConstructionSpec fromScenario(const open::Scenario& s);  // throws open::DocumentError
};

// The shape a <shape> asks for: its rows, or its file beside the scenario or in
// share/ves/shapes, and its seed. Throws open::DocumentError at the <shape>.
vc::Shape loadShape(const ShapeSpec& spec, const std::filesystem::path& scenarioDirectory);

// The largest agent of any group (world units).
double largestAgent(const open::Scenario& s);

// The element names the construction world takes.
inline const std::vector<std::string>& constructionParts() {
  static const std::vector<std::string> names{"blocks", "shape", "structure"};
  return names;
}

}  // namespace ves::plugins::construction
