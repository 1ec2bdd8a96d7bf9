#pragma once
// <scenario>: one experiment of any world. The schema fixes the structure; the
// attributes of elements that name a plugin are the plugin's parameters,
// checked against the plugin's own declarations when the scenario is
// assembled. What a world needs beyond them is the world plugin's business.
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
  // Parameters set on the command line, with the assignment that set them
  // ("--set PATH=VALUE"), for errors. Like Origin, never part of identity.
  struct Assignments {
    std::vector<std::pair<std::string, std::string>> by;
    bool operator==(const Assignments&) const { return true; }
  } assigned;

  const std::string* parameter(std::string_view name) const;
  // "--set PATH=VALUE" when the command line set `name`, else nullptr.
  const std::string* assignment(std::string_view name) const;
  static PluginUse fromElement(const Element& e);  // an element naming a plugin
  bool operator==(const PluginUse&) const = default;
};

struct RunSettings {
  std::uint64_t seed = 1;
  double timestep = 1.0 / 60.0;
  std::uint64_t framesMax = 200000;
  // Threads for the sense and control phases; 0: every core. Results do not
  // depend on it (the same seed gives the same frames for any count).
  int threads = 0;
  std::string broadphase = "sized";  // sized | dynamic-tree (Bullet's broadphase)
  int physicsRegions = 1;  // Bullet worlds side by side in strips across the arena
  bool operator==(const RunSettings&) const = default;
};

// A few agents configured differently from the rest: agents first..last get
// one parameter of one of their plugins set to another value (e.g. the
// original sweep driver's newest agent with a shorter sensor range).
struct AgentVariation {
  int first = 0, last = 0;  // agent indices, inclusive
  std::string element;      // "controller", "avoidance", "sensor" or "actuator"
  std::string label;        // the sensor's or actuator's label
  std::string parameter;
  std::string value;
  Origin origin;
  bool operator==(const AgentVariation&) const = default;
  // Whether this variation changes `use` (its element, and for a sensor or
  // an actuator its label).
  bool targets(const PluginUse& use) const {
    return element == use.element && ((element != "sensor" && element != "actuator") || label == use.label);
  }
};

// Where a group's agents start: uniformly inside a region (the world's rules
// for overlap still hold) or at given poses, one an agent. Neither: wherever
// the world places agents.
struct AgentRegion {
  double minX = 0, minY = 0, maxX = 0, maxY = 0;
  Origin origin;
  bool operator==(const AgentRegion&) const = default;
};

struct AgentPose {
  double x = 0, y = 0;
  double heading = 0;  // degrees, counter-clockwise from +x
  Origin origin;
  bool operator==(const AgentPose&) const = default;
};

// One group of agents (an <agents> element): its bodies, plugins and start.
// Agents are numbered across groups in document order.
struct AgentSettings {
  std::string name;   // required once there are two groups; unique
  int count = 1;
  double size = 1.0;
  double mass = 1.0;
  std::string shape;  // "box" or "cylinder"; empty: the world's own agents' shape
  PluginUse controller;
  std::optional<PluginUse> avoidance;
  std::vector<PluginUse> sensors;
  std::vector<PluginUse> actuators;  // besides those the world equips its agents with
  std::vector<AgentVariation> variations;  // in document order; later ones win
  std::optional<AgentRegion> region;
  std::vector<AgentPose> poses;  // empty, or one for each agent
  Origin origin;  // the <agents> element
  bool operator==(const AgentSettings&) const = default;
  // "group 'NAME'" or "the agents", for messages.
  std::string title() const { return name.empty() ? "the agents" : "group '" + name + "'"; }
};

// <faults>: failure injection. Each kind of fault draws from random streams
// of its own, so turning faults on changes nothing else in a run.
struct FaultSettings {
  double agentFailure = 0;   // failures per agent per simulated minute; a failed agent stops for good
  double pauseRate = 0;      // pauses per agent per simulated minute
  double pauseSeconds = 10;  // how long a pause lasts
  // The world's own faults (attributes its schema fragment declares), as
  // written: the world reads and checks them.
  std::vector<std::pair<std::string, std::string>> world;
  Origin origin;
  const std::string* worldFault(std::string_view name) const {
    for (const auto& [k, v] : world)
      if (k == name) return &v;
    return nullptr;
  }
  bool operator==(const FaultSettings& o) const {
    return agentFailure == o.agentFailure && pauseRate == o.pauseRate && pauseSeconds == o.pauseSeconds && world == o.world;
  }
};

struct Scenario {
  std::string name;
  std::string description;
  RunSettings run;
  PluginUse world;
  // The world plugin's own elements (the construction world's <blocks>,
  // <shape>, <structure>), as read: each world declares them in its schema
  // fragment and reads them into its own settings.
  std::vector<Element> worldParts;
  std::vector<AgentSettings> groups;  // at least one
  int agentCount() const;             // over every group
  std::optional<FaultSettings> faults;
  std::optional<Element> render;  // read by framework/render; carried through as is
  std::filesystem::path directory;  // where relative files are looked up; not serialised

  static Scenario fromElement(const Element& root);  // root must be schema-valid
  // The world parts called `name`, in document order.
  std::vector<const Element*> parts(std::string_view name) const;
  Element toElement() const;
  bool operator==(const Scenario& o) const;
};

}  // namespace ves::open
