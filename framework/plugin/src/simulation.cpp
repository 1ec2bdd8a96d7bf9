#include "ves/plugin/simulation.h"

#include "describe_use.h"
#include "fault_schedule.h"
#include "parallel.h"
#include "world_limits.h"

#include <algorithm>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <thread>

#include "ves/open/document_error.h"
#include "ves/plugin/actuator.h"
#include "ves/plugin/avoidance.h"
#include "ves/plugin/controller.h"
#include "ves/plugin/measure.h"

namespace ves::plugin {
namespace {

// A checked, ready-to-instantiate plugin use.
struct Prepared {
  const PluginInfo* info = nullptr;
  Params params;
  const open::PluginUse* use = nullptr;

  std::unique_ptr<Plugin> makePlugin() const {
    try {
      return info->create(params);
    } catch (const open::DocumentError&) {
      throw;
    } catch (const std::exception& e) {
      throw open::DocumentError(use->origin.source, use->origin.line, use->origin.column, describe(*use) + ": " + e.what());
    }
  }

  template <class T>
  std::unique_ptr<T> make() const {
    std::unique_ptr<Plugin> p = makePlugin();
    T* t = dynamic_cast<T*>(p.get());
    if (!t)
      throw open::DocumentError(use->origin.source, use->origin.line, use->origin.column,
                                describe(*use) + ": plugin does not implement the " + use->element + " interface");
    p.release();
    return std::unique_ptr<T>(t);
  }
};

Prepared prepare(const Registry& r, Kind kind, const open::PluginUse& use) {
  Prepared p;
  p.info = &r.require(kind, use.plugin, use.origin);
  p.params = Params::resolve(p.info->params, use, describe(use));
  p.use = &use;
  return p;
}

// Constructing one instance checks what the parameter types cannot (a colour
// name, an angle's range) before anything is built.
template <class T>
Prepared checked(const Registry& r, Kind kind, const open::PluginUse& use) {
  Prepared p = prepare(r, kind, use);
  p.make<T>();
  return p;
}

// A controller plugin is one per agent (Controller) or one per group
// (GroupController); true for the latter.
bool checkedController(const Registry& r, const open::PluginUse& use, Prepared& out) {
  out = prepare(r, Kind::controller, use);
  std::unique_ptr<Plugin> p = out.makePlugin();
  if (dynamic_cast<Controller*>(p.get())) return false;
  if (dynamic_cast<GroupController*>(p.get())) return true;
  throw open::DocumentError(use.origin.source, use.origin.line, use.origin.column,
                            describe(use) + ": plugin does not implement the controller interface");
}

// What stands in for a group controller in each of its agents: the agent's
// measures are the group controller's values for it; its state is the group
// controller's (checkpointed once, as the group's).
class GroupMember final : public Controller {
 public:
  GroupMember(const GroupController& group, std::size_t position) : group_(group), position_(position) {}
  void control(ControlContext&) override {}
  std::vector<MetricSpec> metrics() const override { return group_.metrics(); }
  double metric(std::size_t k) const override { return group_.metric(position_, k); }
  bool savesState() const override { return true; }

 private:
  const GroupController& group_;
  std::size_t position_;
};

[[noreturn]] void rethrowAt(const open::PluginUse& use, const std::exception& e) {
  throw open::DocumentError(use.origin.source, use.origin.line, use.origin.column, describe(use) + ": " + e.what());
}

}  // namespace


// One agent's plugins, checked: the scenario's, or a variation's copy of them.
struct Simulation::PluginSet {
  std::vector<Prepared> sensors, actuators;
  Prepared controller;
  bool groupControl = false;  // the controller is a GroupController
  std::optional<Prepared> avoidance;
};

namespace {

// The agents' host runs after the world's own systems of a phase.
constexpr int kAgentsPriority = 100;

open::PluginUse varied(open::PluginUse use, const open::AgentVariation& v) {
  use.origin = v.origin;  // errors in the new value point at the <vary>
  for (auto& [k, val] : use.parameters)
    if (k == v.parameter) {
      val = v.value;
      return use;
    }
  use.parameters.emplace_back(v.parameter, v.value);
  return use;
}

bool labelled(std::string_view element) { return element == "sensor" || element == "actuator"; }

template <class F>
void bindAt(const open::PluginUse& use, F&& bind) {
  try {
    bind();
  } catch (const open::DocumentError&) {
    throw;
  } catch (const std::exception& e) {
    rethrowAt(use, e);
  }
}

}  // namespace

// One group's devices (its own, then the world's equipment it did not
// declare a device of the same label for), checked plugin sets (the group's,
// and one per distinct set of <vary> that covers some of its agents) and the
// segments of agent indices that use them.
void Simulation::planGroup(const open::AgentSettings& group, int first, const std::vector<open::PluginUse>& equipment,
                           const Registry& registry) {
  Devices devices;
  auto declared = [](const std::vector<open::PluginUse>& uses, std::vector<const open::PluginUse*>& out) {
    std::set<std::string> seen;
    for (const open::PluginUse& u : uses) {
      if (u.label.empty())
        throw open::DocumentError(u.origin.source, u.origin.line, u.origin.column,
                                  u.element + " (" + u.plugin + ") needs a label so controllers can find it");
      if (!seen.insert(u.label).second)
        throw open::DocumentError(u.origin.source, u.origin.line, u.origin.column, "duplicate " + u.element + " label '" + u.label + "'");
      out.push_back(&u);
    }
  };
  declared(group.sensors, devices.sensors);
  declared(group.actuators, devices.actuators);
  for (open::PluginUse e : equipment) {
    auto& uses = e.element == "actuator" ? devices.actuators : devices.sensors;
    if (std::any_of(uses.begin(), uses.end(), [&e](const open::PluginUse* u) { return u->label == e.label; })) continue;
    e.origin = group.origin;  // the world's device, for this <agents> element's agents
    equipmentUses_.push_back(std::move(e));
    uses.push_back(&equipmentUses_.back());
  }

  const double timestep = scenario_.run.timestep;
  auto makeSet = [&](auto&& use) {  // each use passed through `use` (a variation's copy)
    auto set = std::make_unique<PluginSet>();
    for (const open::PluginUse* s : devices.sensors) set->sensors.push_back(checked<Sensor>(registry, Kind::sensor, use(*s)));
    for (const open::PluginUse* a : devices.actuators) set->actuators.push_back(checked<Actuator>(registry, Kind::actuator, use(*a)));
    set->groupControl = checkedController(registry, use(group.controller), set->controller);
    checkSpeeds(set->controller.info->params, set->controller.params, *set->controller.use, describe(*set->controller.use), group, timestep);
    if (group.avoidance) set->avoidance = checked<Avoidance>(registry, Kind::avoidance, use(*group.avoidance));
    return set;
  };
  const std::size_t base = sets_.size();
  segments_.emplace_back(first, base);
  sets_.push_back(makeSet([](const open::PluginUse& u) -> const open::PluginUse& { return u; }));

  const auto& vars = group.variations;
  for (const open::AgentVariation& v : vars) {
    auto fail = [&v](const std::string& m) { throw open::DocumentError(v.origin.source, v.origin.line, v.origin.column, "<vary>: " + m); };
    if (v.last >= group.count)
      fail("agent " + std::to_string(v.last) + " does not exist (" + group.title() + " has " + std::to_string(group.count) +
           " agents, numbered from 0)");
    bool found = v.targets(group.controller) || (group.avoidance && v.targets(*group.avoidance));
    for (const auto* uses : {&devices.sensors, &devices.actuators})
      for (const open::PluginUse* u : *uses) found = found || v.targets(*u);
    if (!found)
      fail(labelled(v.element) ? group.title() + " have no " + v.element + " labelled '" + v.label + "'" : group.title() + " have no <" + v.element + ">");
  }
  // Between consecutive first/last+1 bounds every agent has the same
  // variations: one segment each, so a billion agents cost nothing here.
  std::map<std::vector<std::size_t>, std::size_t> setOf;
  std::set<int> bounds;
  for (const open::AgentVariation& v : vars) bounds.insert(v.first), bounds.insert(v.last + 1);
  for (int i : bounds) {
    if (i >= group.count) break;
    std::vector<std::size_t> key;
    for (std::size_t k = 0; k < vars.size(); ++k)
      if (vars[k].first <= i && i <= vars[k].last) key.push_back(k);
    std::size_t set = base;
    if (!key.empty()) {
      auto [it, fresh] = setOf.emplace(key, sets_.size());
      if (fresh)
        sets_.push_back(makeSet([&](const open::PluginUse& use) -> const open::PluginUse& {
          open::PluginUse u = use;
          bool changed = false;
          for (std::size_t k : key)
            if (vars[k].targets(use)) u = varied(std::move(u), vars[k]), changed = true;
          if (!changed) return use;
          variedUses_.push_back(std::move(u));
          return variedUses_.back();
        }));
      set = it->second;
    }
    if (segments_.back().first == first + i) segments_.back().second = set;
    else segments_.emplace_back(first + i, set);
  }
  devices_.push_back(std::move(devices));
}

Simulation::Simulation(const open::Scenario& scenario, const Registry& registry, ScriptPolicy scripts)
    : scenario_(scenario), scripts_(std::move(scripts)) {
  // Check every label and parameter first: nothing is built for a bad scenario.
  Prepared world = prepare(registry, Kind::world, scenario_.world);
  worldPlugin_ = world.make<WorldPlugin>();

  const std::vector<open::PluginUse> equipment = worldPlugin_->equipment();
  int first = 0;  // the group's first agent
  for (const open::AgentSettings& group : scenario_.groups) {
    planGroup(group, first, equipment, registry);
    first += group.count;
  }

  const std::vector<std::string> takes = worldPlugin_->partNames();
  for (const open::Element& part : scenario_.worldParts)
    if (std::find(takes.begin(), takes.end(), part.name) == takes.end()) {
      std::string list;
      for (const std::string& t : takes) list += (list.empty() ? "<" : ", <") + t + ">";
      throw open::DocumentError(part.source, part.line, part.column,
                                "<" + part.name + "> is not part of world '" + scenario_.world.plugin + "' (it takes " +
                                    (list.empty() ? "no elements besides <world> and <agents>" : list) + ")");
    }
  if (scenario_.faults) {
    const std::vector<std::string> known = worldPlugin_->faultNames();
    for (const auto& [name, value] : scenario_.faults->world)
      if (std::find(known.begin(), known.end(), name) == known.end()) {
        std::string list;
        for (const std::string& k : known) list += ", " + k;
        const open::Origin& o = scenario_.faults->origin;
        throw open::DocumentError(o.source, o.line, o.column,
                                  "<faults " + name + "> is not a fault of world '" + scenario_.world.plugin + "' (it has agent-failure, pause-rate, pause-seconds" +
                                      list + ")");
      }
  }
  core::WorldConfig config = worldPlugin_->configure(scenario_, registry);
  config.seed = scenario_.run.seed;
  config.timestep = scenario_.run.timestep;
  config.broadphase = scenario_.run.broadphase == "dynamic-tree" ? core::Broadphase::dynamicTree : core::Broadphase::sized;
  config.physicsRegions = scenario_.run.physicsRegions;
  checkAgentsFit(scenario_, config);
  if (config.bodies > core::WorldConfig::kMaxBodies)
    throw open::DocumentError(scenario_.world.origin.source, scenario_.world.origin.line, scenario_.world.origin.column,
                              "this world would hold " + std::to_string(config.bodies) + " bodies; VES supports at most " +
                                  std::to_string(core::WorldConfig::kMaxBodies));
  world_ = std::make_unique<core::World>(config);

  BuildContext ctx{*world_, scenario_, registry};
  std::vector<core::EntityId> bodies = worldPlugin_->build(ctx);
  if (static_cast<int>(bodies.size()) != scenario_.agentCount())
    throw std::logic_error("world plugin '" + scenario_.world.plugin + "' built " + std::to_string(bodies.size()) + " agents for " +
                           std::to_string(scenario_.agentCount()));
  agents_.reserve(bodies.size());
  std::map<std::size_t, std::size_t> groupOfSet;     // plugin set -> its group controller
  std::vector<std::vector<std::size_t>> members;     // by group controller: its agents
  members.resize(sets_.size());
  for (std::size_t i = 0, group = 0, next = static_cast<std::size_t>(scenario_.groups[0].count); i < bodies.size(); ++i) {
    while (i >= next) next += static_cast<std::size_t>(scenario_.groups[++group].count);
    Agent a(static_cast<int>(i), bodies[i], static_cast<int>(group));
    const PluginSet& set = pluginsOf(static_cast<int>(i));
    for (const Prepared& s : set.sensors) a.addSensor(s.use->label, s.make<Sensor>());
    for (const Prepared& x : set.actuators) a.addActuator(x.use->label, x.make<Actuator>());
    if (set.groupControl) {
      auto [it, fresh] = groupOfSet.emplace(setOf(static_cast<int>(i)), groupControls_.size());
      if (fresh) {
        std::unique_ptr<Plugin> p = set.controller.makePlugin();
        groupControls_.push_back({std::unique_ptr<GroupController>(static_cast<GroupController*>(p.release())), {}, static_cast<int>(group), {}});
      }
      GroupControl& g = groupControls_[it->second];
      a.setController(std::make_unique<GroupMember>(*g.controller, members[it->second].size()));
      members[it->second].push_back(i);
    } else {
      a.setController(set.controller.make<Controller>());
    }
    if (set.avoidance) a.setAvoidance(set.avoidance->make<Avoidance>());
    agents_.push_back(std::move(a));
  }
  for (std::size_t g = 0; g < groupControls_.size(); ++g)
    for (std::size_t i : members[g]) groupControls_[g].agents.push_back(&agents_[i]);
  worldPlugin_->bindAgents(agents_);
  for (Agent& a : agents_) {
    const PluginSet& set = pluginsOf(a.index());
    for (std::size_t k = 0; k < set.sensors.size(); ++k)
      bindAt(*set.sensors[k].use, [&] {
        a.sensors()[k].second->bind({a, a.sensors()[k].first, Kind::sensor, *worldPlugin_, *world_});
      });
    for (std::size_t k = 0; k < set.actuators.size(); ++k)
      bindAt(*set.actuators[k].use, [&] {
        a.actuators()[k].second->bind({a, a.actuators()[k].first, Kind::actuator, *worldPlugin_, *world_});
      });
    if (a.avoidance()) bindAt(*set.avoidance->use, [&] { a.avoidance()->bind(a); });
    bindAt(*set.controller.use, [&] {
      ControlContext cc{a, 0, world_->timestep(), world_->seeds()};
      a.controller()->bind(cc);
    });
  }
  for (GroupControl& g : groupControls_) {
    const open::AgentSettings& settings = scenario_.groups[static_cast<std::size_t>(g.group)];
    bindAt(*pluginsOf(g.agents.front()->index()).controller.use, [&] {
      GroupContext gc{g.agents, 0, world_->timestep(), world_->seeds(), settings.name, scenario_.directory, {}, &scripts_};
      g.controller->bind(gc);
    });
  }
  for (Agent& a : agents_) {
    for (const auto& [label, s] : a.sensors())
      if (s->senses()) a.sensing_.push_back(s.get());
    for (const auto& [label, x] : a.actuators())
      if (x->acts()) a.acting_.push_back(x.get());
  }

  parallel_ = std::make_unique<Parallel>(scenario_.run.threads);
  world_->setForEach([this](std::size_t n, const std::function<void(std::size_t)>& f) { parallel_->overIndices(n, f); });
  failed_.assign(agents_.size(), 0);
  if (scenario_.faults && (scenario_.faults->agentFailure > 0 || scenario_.faults->pauseRate > 0))
    faults_ = std::make_unique<FaultSchedule>(*scenario_.faults, world_->seeds(), static_cast<int>(agents_.size()),
                                              scenario_.run.timestep);
  // A failed or paused agent neither senses nor decides; it stands still.
  world_->addSystem(core::ReadPhase::sense, "sensors", [this](const core::World& w) {
    parallel_->overAgents(agents_, [this, &w](Agent& a) {
      if (faults_ && down(a.index(), w.frame())) return;
      SenseContext sc{w, a};
      for (Sensor* s : a.sensing_) s->sense(sc);
    });
  }, kAgentsPriority);
  world_->addSystem(core::ReadPhase::control, "controllers", [this](const core::World& w) {
    parallel_->overAgents(agents_, [this, &w](Agent& a) {
      if (faults_ && down(a.index(), w.frame())) return standDown(a, w.frame());
      ControlContext cc{a, w.frame(), w.timestep(), w.seeds()};
      a.controller()->control(cc);
    });
  }, kAgentsPriority);
  if (!groupControls_.empty())
    world_->addSystem(core::ReadPhase::control, "group controllers", [this](const core::World& w) { controlGroups(w.frame()); },
                      kAgentsPriority + 1);
  world_->addSystem(core::WritePhase::act, "actuators", [this](core::World& w) {
    if (faults_)
      for (Agent& a : agents_) {
        auto& f = failed_[static_cast<std::size_t>(a.index())];
        if (f || !faults_->failed(a.index(), w.frame())) continue;
        f = 1;
        ++failedCount_;
        w.log().add({w.frame(), "agent-failed", a.index(), core::kNoEntity, 0, 0, {}});
      }
    // Each agent's actuators set only its own body.
    parallel_->overAgents(agents_, [&w](Agent& a) {
      a.commanded_ = {};
      ActContext ac{w, a, a.commanded_};
      for (Actuator* x : a.acting_) x->act(ac);
    });
  }, kAgentsPriority);
}

std::size_t Simulation::setOf(int agent) const {
  // The last segment starting at or before the agent.
  auto it = std::upper_bound(segments_.begin(), segments_.end(), agent,
                             [](int a, const std::pair<int, std::size_t>& seg) { return a < seg.first; });
  return it == segments_.begin() ? 0 : std::prev(it)->second;
}

const Simulation::PluginSet& Simulation::pluginsOf(int agent) const { return *sets_[setOf(agent)]; }

void Simulation::standDown(Agent& a, std::uint64_t frame) {
  a.mode = failed_[static_cast<std::size_t>(a.index())] || faults_->failed(a.index(), frame) ? "failed" : "paused";
  for (const auto& [label, x] : a.actuators()) x->halt();
}

void Simulation::interrupt(const std::string& why) {
  for (GroupControl& g : groupControls_) g.controller->interrupt(why);
}

// One group at a time, in order: a group controller may call into an
// interpreter that runs one call at a time anyway, and the order is fixed.
void Simulation::controlGroups(std::uint64_t frame) {
  for (GroupControl& g : groupControls_) {
    if (faults_) {
      g.down.resize(g.agents.size());
      for (std::size_t p = 0; p < g.agents.size(); ++p) g.down[p] = down(g.agents[p]->index(), frame) ? 1 : 0;
    }
    GroupContext gc{g.agents, frame, world_->timestep(), world_->seeds(), scenario_.groups[static_cast<std::size_t>(g.group)].name,
                    scenario_.directory, g.down};
    g.controller->control(gc);
    if (faults_)
      for (std::size_t p = 0; p < g.agents.size(); ++p)
        if (g.down[p]) standDown(*g.agents[p], frame);
  }
}

int Simulation::threads() const { return parallel_->count; }

bool Simulation::down(int agent, std::uint64_t frame) const {
  return faults_->failed(agent, frame) || faults_->paused(agent, frame);
}

std::optional<std::string> Simulation::cannotComplete() const {
  if (failedCount_ > 0 && failedCount_ == static_cast<int>(agents_.size()))
    return "all " + std::to_string(agents_.size()) + " agents have failed";
  return worldPlugin_->cannotComplete(failed_);
}

Simulation::~Simulation() {
  groupControls_.clear();  // before the agents they control
  agents_.clear();  // plugins before the world they point into
}

void Simulation::step() { world_->step(); }

open::State Simulation::state(bool running) const {
  open::State s;
  s.scenario = scenario_.name;
  s.frame = world_->frame();
  s.running = running;
  s.completed = worldPlugin_->completed();
  s.progress = worldPlugin_->progressText();
  s.groups = groupsOf(scenario_);
  s.metrics = measure(*this);
  for (const Agent& a : agents_) {
    open::AgentState as;
    as.index = a.index();
    as.group = a.group();
    auto p = a.position(*world_);
    as.x = p.x;
    as.y = p.y;
    as.mode = a.mode;
    s.agents.push_back(as);
  }
  return s;
}

}  // namespace ves::plugin
