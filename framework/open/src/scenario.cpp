#include "ves/open/scenario.h"

#include <limits>
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "ves/open/document_error.h"
#include "ves/open/value_text.h"
#include "ves/open/xml_writer.h"

namespace ves::open {
namespace {

Origin originOf(const Element& e) { return {e.source, e.line, e.column}; }

// The schema has checked types already; these only convert.
double realAttr(const Element& e, std::string_view key, double fallback) {
  const std::string* v = e.attribute(key);
  if (!v) return fallback;
  auto d = toDouble(*v);
  if (!d) throw DocumentError(e.source, e.line, e.column, "attribute '" + std::string(key) + "' of <" + e.name + "> is not a finite number: '" + *v + "'");
  return *d;
}

std::int64_t intAttr(const Element& e, std::string_view key, std::int64_t fallback) {
  const std::string* v = e.attribute(key);
  if (!v) return fallback;
  auto i = toInteger(*v);
  if (!i) throw DocumentError(e.source, e.line, e.column, "attribute '" + std::string(key) + "' of <" + e.name + "> is not an integer: '" + *v + "'");
  return *i;
}

PluginUse pluginUse(const Element& e) {
  PluginUse use;
  use.element = e.name;
  use.origin = originOf(e);
  for (const auto& [k, v] : e.attributes) {
    if (k == "plugin") use.plugin = v;
    else if (k == "label") use.label = v;
    else use.parameters.emplace_back(k, v);
  }
  use.assigned.by = e.assignedBy;
  return use;
}

Element pluginElement(const PluginUse& use) {
  Element e;
  e.name = use.element;
  if (!use.label.empty()) e.setAttribute("label", use.label);
  e.setAttribute("plugin", use.plugin);
  for (const auto& [k, v] : use.parameters) e.setAttribute(k, v);
  return e;
}

// path is controller.P, avoidance.P, sensor[LABEL].P or actuator[LABEL].P (the schema checks the form).
AgentVariation variation(const Element& e) {
  AgentVariation v;
  v.origin = originOf(e);
  const std::int64_t first = intAttr(e, "first", 0), last = intAttr(e, "last", first);
  constexpr std::int64_t kMaxIndex = 2'000'000'000;  // agents.count is an int
  if (first > kMaxIndex || last > kMaxIndex)
    throw DocumentError(e.source, e.line, e.column, "<vary>: agent index " + std::to_string(std::max(first, last)) + " is beyond any agent count");
  v.first = static_cast<int>(first);
  v.last = static_cast<int>(last);
  if (v.last < v.first)
    throw DocumentError(e.source, e.line, e.column, "<vary>: last (" + std::to_string(v.last) + ") is before first (" + std::to_string(v.first) + ")");
  const std::string path = e.attributeOr("path", "");
  const std::size_t dot = path.rfind('.');
  std::string head = path.substr(0, dot);
  v.parameter = dot == std::string::npos ? "" : path.substr(dot + 1);
  if (head.starts_with("sensor[") && head.ends_with("]")) {
    v.element = "sensor";
    v.label = head.substr(7, head.size() - 8);
  } else if (head.starts_with("actuator[") && head.ends_with("]")) {
    v.element = "actuator";
    v.label = head.substr(9, head.size() - 10);
  } else {
    v.element = head;
  }
  if (v.parameter.empty() || (v.element != "sensor" && v.element != "actuator" && v.element != "controller" && v.element != "avoidance") ||
      v.parameter == "plugin" || v.parameter == "label")
    throw DocumentError(e.source, e.line, e.column,
                        "<vary>: path must be controller.NAME, avoidance.NAME, sensor[LABEL].NAME or actuator[LABEL].NAME, got '" + path + "'");
  v.value = e.attributeOr("value", "");
  return v;
}

Element variationElement(const AgentVariation& v) {
  Element e;
  e.name = "vary";
  e.setAttribute("first", std::to_string(v.first));
  e.setAttribute("last", std::to_string(v.last));
  e.setAttribute("path", (v.label.empty() ? v.element : v.element + "[" + v.label + "]") + "." + v.parameter);
  e.setAttribute("value", v.value);
  return e;
}

AgentSettings group(const Element& c) {
  AgentSettings g;
  g.origin = originOf(c);
  g.name = c.attributeOr("name", "");
  // Past the int range a count would wrap (4294967297 would be 1 agent);
  // no world holds more than a million bodies anyway.
  constexpr std::int64_t kMostAgents = 1'000'000;
  const std::int64_t count = intAttr(c, "count", 1);
  if (count < 1 || count > kMostAgents)
    throw DocumentError(c.source, c.line, c.column,
                        "attribute 'count' of <agents> is " + std::to_string(count) + "; it takes 1 to " + std::to_string(kMostAgents));
  g.count = static_cast<int>(count);
  g.size = realAttr(c, "size", 1.0);
  g.mass = realAttr(c, "mass", 1.0);
  g.shape = c.attributeOr("shape", "");
  for (const Element& a : c.children) {
    if (a.name == "controller") g.controller = pluginUse(a);
    else if (a.name == "avoidance") g.avoidance = pluginUse(a);
    else if (a.name == "sensor") g.sensors.push_back(pluginUse(a));
    else if (a.name == "actuator") g.actuators.push_back(pluginUse(a));
    else if (a.name == "vary") g.variations.push_back(variation(a));
    else if (a.name == "place") {
      std::istringstream in(a.attributeOr("region", ""));
      AgentRegion r;
      r.origin = originOf(a);
      if (!(in >> r.minX >> r.minY >> r.maxX >> r.maxY) || !(in >> std::ws).eof() || !std::isfinite(r.minX) ||
          !std::isfinite(r.minY) || !std::isfinite(r.maxX) || !std::isfinite(r.maxY))
        throw DocumentError(a.source, a.line, a.column, "<place region> must be four numbers: x0 y0 x1 y1");
      if (r.maxX <= r.minX || r.maxY <= r.minY)
        throw DocumentError(a.source, a.line, a.column, "<place region> must have x1 > x0 and y1 > y0");
      g.region = r;
    } else if (a.name == "pose") {
      AgentPose pose;
      pose.origin = originOf(a);
      pose.x = realAttr(a, "x", 0);
      pose.y = realAttr(a, "y", 0);
      pose.heading = realAttr(a, "heading", 0);
      g.poses.push_back(pose);
    }
  }
  if (!g.poses.empty() && static_cast<int>(g.poses.size()) != g.count)
    throw DocumentError(g.poses.front().origin.source, g.poses.front().origin.line, g.poses.front().origin.column,
                        g.title() + (g.name.empty() ? " have " : " has ") + std::to_string(g.poses.size()) + " <pose> elements for " + std::to_string(g.count) +
                            " agents: give one for each agent, or none");
  return g;
}

Element groupElement(const AgentSettings& g) {
  Element a;
  a.name = "agents";
  if (!g.name.empty()) a.setAttribute("name", g.name);
  a.setAttribute("count", std::to_string(g.count));
  a.setAttribute("size", formatDouble(g.size));
  a.setAttribute("mass", formatDouble(g.mass));
  if (!g.shape.empty()) a.setAttribute("shape", g.shape);
  a.children.push_back(pluginElement(g.controller));
  if (g.avoidance) a.children.push_back(pluginElement(*g.avoidance));
  for (const PluginUse& s : g.sensors) a.children.push_back(pluginElement(s));
  for (const PluginUse& x : g.actuators) a.children.push_back(pluginElement(x));
  for (const AgentVariation& v : g.variations) a.children.push_back(variationElement(v));
  if (g.region) {
    Element r;
    r.name = "place";
    r.setAttribute("region", formatDouble(g.region->minX) + " " + formatDouble(g.region->minY) + " " + formatDouble(g.region->maxX) +
                                 " " + formatDouble(g.region->maxY));
    a.children.push_back(std::move(r));
  }
  for (const AgentPose& p : g.poses) {
    Element e;
    e.name = "pose";
    e.setAttribute("x", formatDouble(p.x));
    e.setAttribute("y", formatDouble(p.y));
    e.setAttribute("heading", formatDouble(p.heading));
    a.children.push_back(std::move(e));
  }
  return a;
}

// Several groups: each named, no name twice.
void checkGroups(const std::vector<AgentSettings>& groups) {
  std::map<std::string, const AgentSettings*> seen;
  for (const AgentSettings& g : groups) {
    const Origin& o = g.origin;
    if (groups.size() > 1 && g.name.empty())
      throw DocumentError(o.source, o.line, o.column,
                          "<agents> needs a name: this scenario has " + std::to_string(groups.size()) + " groups of agents");
    if (!g.name.empty() && !seen.emplace(g.name, &g).second)
      throw DocumentError(o.source, o.line, o.column,
                          "duplicate group name '" + g.name + "' (first at line " + std::to_string(seen[g.name]->origin.line) + ")");
  }
}

}  // namespace

int Scenario::agentCount() const {
  std::int64_t n = 0;
  for (const AgentSettings& g : groups) n += g.count;
  // Groups of at most a million each: a sum past the int range is refused
  // by the world's body limit long before; never wrap.
  return static_cast<int>(std::min<std::int64_t>(n, std::numeric_limits<int>::max()));
}

PluginUse PluginUse::fromElement(const Element& e) { return pluginUse(e); }

const std::string* PluginUse::assignment(std::string_view key) const {
  for (const auto& [k, v] : assigned.by)
    if (k == key) return &v;
  return nullptr;
}

const std::string* PluginUse::parameter(std::string_view key) const {
  for (const auto& [k, v] : parameters)
    if (k == key) return &v;
  return nullptr;
}

Scenario Scenario::fromElement(const Element& root) {
  if (root.name != "scenario")
    throw DocumentError(root.source, root.line, root.column, "expected <scenario>, found <" + root.name + ">");
  Scenario s;
  s.name = root.attributeOr("name", "");
  if (!root.source.empty() && root.source.front() != '<')
    s.directory = std::filesystem::path(root.source).parent_path();
  for (const Element& c : root.children) {
    if (c.name == "description") {
      s.description = c.text;
    } else if (c.name == "run") {
      s.run.seed = static_cast<std::uint64_t>(intAttr(c, "seed", 1));
      s.run.timestep = realAttr(c, "timestep", 1.0 / 60.0);
      s.run.framesMax = static_cast<std::uint64_t>(intAttr(c, "frames-max", 200000));
      s.run.threads = static_cast<int>(intAttr(c, "threads", 0));
      s.run.broadphase = c.attributeOr("broadphase", "sized");
      s.run.physicsRegions = static_cast<int>(intAttr(c, "physics-regions", 1));
    } else if (c.name == "world") {
      s.world = pluginUse(c);
    } else if (c.name == "agents") {
      s.groups.push_back(group(c));
    } else if (c.name == "faults") {
      FaultSettings f;
      f.origin = originOf(c);
      f.agentFailure = realAttr(c, "agent-failure", 0);
      f.pauseRate = realAttr(c, "pause-rate", 0);
      f.pauseSeconds = realAttr(c, "pause-seconds", 10);
      for (const auto& [k, v] : c.attributes)
        if (k != "agent-failure" && k != "pause-rate" && k != "pause-seconds") f.world.emplace_back(k, v);
      s.faults = f;
    } else if (c.name == "render") {
      s.render = c;
    } else {
      s.worldParts.push_back(c);  // schema-valid, so a member of world-part
    }
  }
  checkGroups(s.groups);
  return s;
}

Element Scenario::toElement() const {
  Element root;
  root.name = "scenario";
  root.setAttribute("name", name);
  if (!description.empty()) {
    Element d;
    d.name = "description";
    d.text = description;
    root.children.push_back(std::move(d));
  }
  Element r;
  r.name = "run";
  r.setAttribute("seed", std::to_string(run.seed));
  r.setAttribute("timestep", formatDouble(run.timestep));
  r.setAttribute("frames-max", std::to_string(run.framesMax));
  if (run.threads) r.setAttribute("threads", std::to_string(run.threads));
  if (run.broadphase != "sized") r.setAttribute("broadphase", run.broadphase);
  if (run.physicsRegions != 1) r.setAttribute("physics-regions", std::to_string(run.physicsRegions));
  root.children.push_back(std::move(r));
  root.children.push_back(pluginElement(world));
  for (const Element& part : worldParts) root.children.push_back(part);
  for (const AgentSettings& g : groups) root.children.push_back(groupElement(g));
  if (faults) {
    Element f;
    f.name = "faults";
    f.setAttribute("agent-failure", formatDouble(faults->agentFailure));
    f.setAttribute("pause-rate", formatDouble(faults->pauseRate));
    f.setAttribute("pause-seconds", formatDouble(faults->pauseSeconds));
    for (const auto& [k, v] : faults->world) f.setAttribute(k, v);
    root.children.push_back(std::move(f));
  }
  if (render) root.children.push_back(*render);
  return root;
}

std::vector<const Element*> Scenario::parts(std::string_view partName) const {
  std::vector<const Element*> found;
  for (const Element& e : worldParts)
    if (e.name == partName) found.push_back(&e);
  return found;
}

bool Scenario::operator==(const Scenario& o) const {
  return name == o.name && description == o.description && run == o.run && world == o.world &&
         worldParts.size() == o.worldParts.size() &&
         std::equal(worldParts.begin(), worldParts.end(), o.worldParts.begin(),
                    [](const Element& x, const Element& y) { return x.sameContent(y); }) &&
         groups == o.groups && faults == o.faults &&
         render.has_value() == o.render.has_value() && (!render || render->sameContent(*o.render));
}

}  // namespace ves::open
