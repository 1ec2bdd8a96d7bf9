#pragma once
// <scenario>: one experiment. The schema fixes the structure; the attributes of
// elements that name a plugin are the plugin's parameters, checked against the
// plugin's own declarations when the scenario is assembled.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ves/open/element.h"
#include "ves/open/origin.h"

namespace ves::open {

struct PluginUse {
  std::string element;  // "world", "sensor", "controller", ...
  std::string label;    // optional, unique among siblings of the same element
  std::string plugin;   // registry label
  std::vector<std::pair<std::string, std::string>> parameters;  // every other attribute
  Origin origin;

  const std::string* parameter(std::string_view name) const;
  bool operator==(const PluginUse&) const = default;
};

struct RunSettings {
  std::uint64_t seed = 1;
  double timestep = 1.0 / 60.0;
  std::uint64_t framesMax = 200000;
  bool operator==(const RunSettings&) const = default;
};

struct BlockSettings {
  int count = 0;
  double size = 1.0;
  double mass = 1.0;
  double friction = 0.5;
  double restitution = 0.0;
  bool operator==(const BlockSettings&) const = default;
};

struct ShapeSpec {
  std::vector<std::string> rows;  // top row first: '#' filled, 'S' seed, '.' empty
  std::string file;               // or a file in share/shapes (or relative to the scenario)
  std::string seed;               // "column,row" of the seed cell, overriding an 'S'
  Origin origin;
  bool operator==(const ShapeSpec&) const = default;
};

struct AgentSettings {
  int count = 1;
  double size = 1.0;
  double mass = 1.0;
  PluginUse controller;
  std::optional<PluginUse> avoidance;
  std::vector<PluginUse> sensors;
  bool operator==(const AgentSettings&) const = default;
};

struct Scenario {
  std::string name;
  std::string description;
  RunSettings run;
  PluginUse world;
  BlockSettings blocks;
  ShapeSpec shape;
  std::optional<PluginUse> structure;
  AgentSettings agents;
  std::optional<Element> render;  // read by framework/render; carried through as is
  std::filesystem::path directory;  // where relative files are looked up; not serialised

  static Scenario fromElement(const Element& root);  // root must be schema-valid
  Element toElement() const;
  bool operator==(const Scenario& o) const;
};

}  // namespace ves::open
