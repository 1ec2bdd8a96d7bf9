#include "ves/plugin/checkpoint.h"

#include <filesystem>

#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "ves/core/rng.h"
#include "ves/open/value_text.h"
#include "ves/open/xml_writer.h"
#include "ves/plugin/abi.h"
#include "ves/plugin/agent.h"
#include "ves/plugin/avoidance.h"
#include "ves/plugin/controller.h"
#include "ves/plugin/plugin_state.h"

namespace ves::plugin {
namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

std::string base64(const std::string& in) {
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < in.size(); i += 3) {
    const unsigned a = static_cast<unsigned char>(in[i]);
    const unsigned b = i + 1 < in.size() ? static_cast<unsigned char>(in[i + 1]) : 0;
    const unsigned c = i + 2 < in.size() ? static_cast<unsigned char>(in[i + 2]) : 0;
    const unsigned v = a << 16 | b << 8 | c;
    out += kAlphabet[v >> 18 & 63];
    out += kAlphabet[v >> 12 & 63];
    out += i + 1 < in.size() ? kAlphabet[v >> 6 & 63] : '=';
    out += i + 2 < in.size() ? kAlphabet[v & 63] : '=';
  }
  return out;
}

std::string unbase64(const std::string& in) {
  std::array<int, 256> value;
  value.fill(-1);
  for (int i = 0; i < 64; ++i) value[static_cast<unsigned char>(kAlphabet[i])] = i;
  std::string out;
  unsigned acc = 0;
  int bits = 0;
  for (char ch : in) {
    if (ch == '=' || ch == ' ' || ch == '\n' || ch == '\r' || ch == '\t') continue;
    const int v = value[static_cast<unsigned char>(ch)];
    if (v < 0) throw std::runtime_error("the kernel state is not base64");
    acc = acc << 6 | static_cast<unsigned>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>(acc >> bits & 0xff);
    }
  }
  return out;
}

// Every plugin of the simulation with where it sits, in a fixed order.
struct Part {
  const Plugin* plugin;
  std::string of, part, label, name;
  int agent = -1;
  const GroupController* group = nullptr;  // says why it cannot be saved
};

std::vector<Part> partsOf(const Simulation& sim) {
  std::vector<Part> parts;
  parts.push_back({&sim.worldPlugin(), "world", "world", "", "world plugin '" + sim.scenario().world.plugin + "'"});
  for (const Agent& a : sim.agents()) {
    const std::string who = "agent " + std::to_string(a.index()) + "'s ";
    parts.push_back({a.controller(), "agent", "controller", "", who + "controller", a.index()});
    if (a.avoidance()) parts.push_back({a.avoidance(), "agent", "avoidance", "", who + "avoidance", a.index()});
    for (const auto& [label, s] : a.sensors()) parts.push_back({s.get(), "agent", "sensor", label, who + "sensor '" + label + "'", a.index()});
    for (const auto& [label, x] : a.actuators())
      parts.push_back({x.get(), "agent", "actuator", label, who + "actuator '" + label + "'", a.index()});
  }
  // A group controller's state is its group's, once (labelled by its place).
  const auto& groups = sim.groupControls();
  for (std::size_t k = 0; k < groups.size(); ++k) {
    const open::AgentSettings& g = sim.scenario().groups[static_cast<std::size_t>(groups[k].group)];
    parts.push_back({groups[k].controller.get(), "group", "controller", std::to_string(k), (g.name.empty() ? std::string("the agents' controller") : g.title() + "'s controller"), -1,
                     groups[k].controller.get()});
  }
  return parts;
}

open::Element stateElement(const Part& p) {
  PluginState s;
  p.plugin->saveState(s);
  open::Element e;
  e.name = "state";
  e.setAttribute("of", p.of);
  if (p.agent >= 0) e.setAttribute("agent", std::to_string(p.agent));
  e.setAttribute("part", p.part);
  if (!p.label.empty()) e.setAttribute("label", p.label);
  for (const auto& [k, v] : s.entries()) {
    open::Element value;
    value.name = "value";
    value.setAttribute("key", k);
    value.text = v;
    e.children.push_back(std::move(value));
  }
  return e;
}

}  // namespace

const char* vesVersion() { return VES_VERSION; }

std::string checkpointProblem(const Simulation& sim) {
  if (std::string why = sim.world().physics().checkpointProblem(); !why.empty()) return why;
  for (const Part& p : partsOf(sim))
    if (!p.plugin->savesState()) {
      const std::string why = p.group ? p.group->checkpointProblem() : "";
      return p.name + " cannot be checkpointed: " + (why.empty() ? "its plugin does not save its state" : why);
    }
  return "";
}

open::Element saveCheckpoint(const Simulation& sim, const open::Element& scenarioTree) {
  if (std::string why = checkpointProblem(sim); !why.empty()) throw std::runtime_error(why);
  open::Element doc;
  doc.name = "checkpoint";
  doc.setAttribute("ves", vesVersion());
  doc.setAttribute("abi", std::to_string(VES_PLUGIN_ABI));
  doc.setAttribute("frame", std::to_string(sim.frame()));
  if (!sim.scenario().directory.empty())
    doc.setAttribute("scenario-directory", std::filesystem::absolute(sim.scenario().directory).lexically_normal().string());
  doc.children.push_back(scenarioTree);
  open::Element core;
  core.name = "core";
  core.setAttribute("encoding", "base64");
  const std::string bytes = sim.world().saveState();
  core.setAttribute("digest", std::to_string(core::hashString(bytes)));  // a damaged copy is refused before it is loaded
  core.text = base64(bytes);
  doc.children.push_back(std::move(core));
  for (const ScriptUse& u : sim.scriptsUsed()) {
    open::Element e;
    e.name = "script";
    e.setAttribute("path", u.path);
    e.setAttribute("digest", u.digest);
    doc.children.push_back(std::move(e));
  }
  const core::World& w = sim.world();
  for (const Agent& a : sim.agents()) {
    open::Element e;
    e.name = "agent";
    e.setAttribute("index", std::to_string(a.index()));
    e.setAttribute("mode", a.mode);
    doc.children.push_back(std::move(e));
  }
  // Poses and velocities for people and tools; the exact state is in <core>.
  for (core::EntityId id = 0; id < w.entities().size(); ++id) {
    const core::Entity& en = w.entities()[id];
    if (en.motion != core::Motion::Dynamic) continue;
    const core::Vec2 v = w.velocity(id);
    open::Element b;
    b.name = "body";
    b.setAttribute("entity", std::to_string(id));
    b.setAttribute("x", open::formatDouble(en.box.x));
    b.setAttribute("y", open::formatDouble(en.box.y));
    b.setAttribute("yaw", open::formatDouble(en.box.yaw));
    b.setAttribute("vx", open::formatDouble(v.x));
    b.setAttribute("vy", open::formatDouble(v.y));
    doc.children.push_back(std::move(b));
  }
  for (const Part& p : partsOf(sim)) doc.children.push_back(stateElement(p));
  return doc;
}

open::Element checkpointScenario(const open::Element& checkpoint) {
  const std::string ves = checkpoint.attributeOr("ves", ""), abi = checkpoint.attributeOr("abi", "");
  if (ves != vesVersion() || abi != std::to_string(VES_PLUGIN_ABI))
    throw std::runtime_error("the checkpoint was made by VES " + ves + " (plugin ABI " + abi + "); this is VES " + vesVersion() +
                             " (ABI " + std::to_string(VES_PLUGIN_ABI) + ")");
  const open::Element* s = checkpoint.child("scenario");
  if (!s) throw std::runtime_error("the checkpoint holds no scenario");
  return *s;
}

std::vector<ScriptUse> checkpointScripts(const open::Element& checkpoint) {
  std::vector<ScriptUse> uses;
  for (const open::Element* e : checkpoint.childrenNamed("script")) uses.push_back({e->attributeOr("path", ""), e->attributeOr("digest", "")});
  return uses;
}

std::filesystem::path checkpointDirectory(const open::Element& checkpoint, const std::filesystem::path& otherwise) {
  const std::string dir = checkpoint.attributeOr("scenario-directory", "");
  return dir.empty() ? otherwise : std::filesystem::path(dir);
}

namespace {
// The kernel's saved bytes, refused when missing or damaged.
std::string kernelState(const open::Element& doc) {
  const open::Element* core = doc.child("core");
  if (!core) throw std::runtime_error("the checkpoint holds no kernel state");
  std::string bytes = unbase64(core->text);
  if (std::to_string(core::hashString(bytes)) != core->attributeOr("digest", ""))
    throw std::runtime_error("the kernel state is damaged (its digest does not match)");
  return bytes;
}
}  // namespace

void checkCheckpoint(const open::Element& doc) {
  checkpointScenario(doc);
  kernelState(doc);
}

void restoreCheckpoint(Simulation& sim, const open::Element& doc) {
  checkpointScenario(doc);
  if (std::string why = checkpointProblem(sim); !why.empty()) throw std::runtime_error(why);
  sim.world().loadState(kernelState(doc));
  if (std::to_string(sim.frame()) != doc.attributeOr("frame", ""))
    throw std::runtime_error("the checkpoint's frame does not match its kernel state");
  if (sim.frame() > sim.scenario().run.framesMax)
    throw std::runtime_error("the checkpoint's frame " + std::to_string(sim.frame()) + " is beyond the scenario's frame limit (" +
                             std::to_string(sim.scenario().run.framesMax) + ")");
  std::size_t agentsSeen = 0;
  for (const open::Element* e : doc.childrenNamed("agent")) {
    const std::string index = e->attributeOr("index", "");
    const std::optional<std::int64_t> parsed = open::toInteger(index);
    if (!parsed || *parsed < 0 || *parsed >= static_cast<std::int64_t>(sim.agents().size()))
      throw std::runtime_error("the checkpoint names agent '" + index + "', which does not exist (there are " +
                               std::to_string(sim.agents().size()) + ")");
    const int i = static_cast<int>(*parsed);
    Agent& a = sim.agents()[static_cast<std::size_t>(i)];
    a.mode = e->attributeOr("mode", "");
    ++agentsSeen;
  }
  if (agentsSeen != sim.agents().size()) throw std::runtime_error("the checkpoint has another number of agents");
  // Each part's state, matched by where it sits.
  const std::vector<open::Element> states = [&] {
    std::vector<open::Element> v;
    for (const open::Element* e : doc.childrenNamed("state")) v.push_back(*e);
    return v;
  }();
  for (const Part& p : partsOf(sim)) {
    const open::Element* found = nullptr;
    for (const open::Element& e : states)
      if (e.attributeOr("of", "") == p.of && e.attributeOr("part", "") == p.part && e.attributeOr("label", "") == p.label &&
          (p.agent < 0 || e.attributeOr("agent", "") == std::to_string(p.agent)))
        found = &e;
    if (!found) throw std::runtime_error("the checkpoint has no state for " + p.name);
    PluginState s;
    s.setEntityCount(static_cast<std::uint32_t>(sim.world().entities().size()));
    for (const open::Element& v : found->children) s.setEntry(v.attributeOr("key", ""), v.text);
    try {
      const_cast<Plugin*>(p.plugin)->loadState(s);
    } catch (const std::exception& x) {
      throw std::runtime_error(p.name + ": " + x.what());
    }
  }
}

}  // namespace ves::plugin
