#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "ves/open/document_error.h"
#include "ves/plugin/abi.h"
#include "ves/open/document_reader.h"
#include "ves/open/scenario_loader.h"
#include "ves/open/parameter_path.h"
#include "ves/open/xml_writer.h"
#include "scenario_worlds.h"
#include "ves/plugin/checkpoint.h"
#include "ves/plugin/controller.h"
#include "ves/plugin/loader.h"
#include "ves/plugin/parameter_catalogue.h"
#include "ves/plugin/registry.h"
#include "ves/plugin/simulation.h"

using namespace ves;
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> builtIn() { return plugin::Loader::defaultDirectories(); }

const plugin::Registry& registry() {
  static plugin::Registry r = [] {
    plugin::Registry reg;
    plugin::Loader(builtIn()).loadAll(reg);
    return reg;
  }();
  return r;
}

std::string loadError(const std::vector<fs::path>& dirs) {
  plugin::Registry r;
  try {
    plugin::Loader(dirs).loadAll(r);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

open::Scenario thesis(const std::vector<std::string>& sets = {}) {
  static open::DocumentReader reader(open::defaultSchemaFile());
  return open::loadScenario(reader, std::string(VES_SOURCE_DIR) + "/xml/scenarios/thesis-testcase.xml", sets);
}

}  // namespace

TEST(Loader, FindsEveryBuiltInPlugin) {
  for (auto [kind, label] : std::vector<std::pair<plugin::Kind, std::string>>{
           {plugin::Kind::world, "construction"},
           {plugin::Kind::sensor, "sonar-ring"},
           {plugin::Kind::sensor, "ray-proximity"},
           {plugin::Kind::sensor, "colour-detector"},
           {plugin::Kind::sensor, "hold"},
           {plugin::Kind::sensor, "perimeter"},
           {plugin::Kind::part, "communicating-blocks"},
           {plugin::Kind::avoidance, "vff"},
           {plugin::Kind::controller, "builder"}}) {
    const plugin::PluginInfo* p = registry().find(kind, label);
    ASSERT_NE(p, nullptr) << label;
    EXPECT_FALSE(p->doc.empty()) << label;
    EXPECT_NE(p->module.find("ves-"), std::string::npos) << label;
  }
}

TEST(Loader, UnknownLabelListsTheKnownOnes) {
  try {
    registry().require(plugin::Kind::sensor, "lidar", {"s.xml", 4, 7});
    FAIL();
  } catch (const open::DocumentError& e) {
    std::string m = e.what();
    EXPECT_EQ(m.rfind("s.xml:4:7: unknown sensor plugin 'lidar'; known: ", 0), 0u) << m;
    EXPECT_NE(m.find("sonar-ring"), std::string::npos) << m;
  }
}

// A label found again in a later folder (a build tree ahead of the install,
// or the other way round) is taken from the first folder; nothing is refused.
TEST(Loader, ALabelInALaterFolderGivesWayToTheFirst) {
  auto dirs = builtIn();
  dirs.push_back(fs::path(VES_TEST_PLUGINS) / "duplicate");
  plugin::Registry r;
  plugin::Loader(dirs).loadAll(r);
  const plugin::PluginInfo* hold = r.find(plugin::Kind::sensor, "hold");
  ASSERT_NE(hold, nullptr);
  EXPECT_NE(hold->module.find("ves-sensors.so"), std::string::npos) << hold->module;
}

// Twice in one folder is a packaging mistake: refused, naming both modules.
TEST(Loader, DuplicateLabelInOneFolderNamesBothModules) {
  const fs::path dir = fs::temp_directory_path() / ("ves-twice-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path sensors = builtIn().back() / "ves-sensors.so";  // the installed folder (the build tree's)
  fs::copy_file(sensors, dir / "ves-sensors.so");
  fs::copy_file(fs::path(VES_TEST_PLUGINS) / "duplicate" / "ves-duplicate.so", dir / "ves-duplicate.so");
  std::string e = loadError({dir});
  fs::remove_all(dir);
  EXPECT_NE(e.find("duplicate sensor plugin label 'hold'"), std::string::npos) << e;
  EXPECT_NE(e.find("ves-sensors.so"), std::string::npos) << e;
  EXPECT_NE(e.find("ves-duplicate.so"), std::string::npos) << e;
}

TEST(Loader, WrongAbiRefusedNamingBothVersions) {
  std::string e = loadError({fs::path(VES_TEST_PLUGINS) / "wrong-abi"});
  EXPECT_NE(e.find("ves-wrong-abi.so: built for plugin ABI 999, but this VES uses ABI " + std::to_string(VES_PLUGIN_ABI)),
            std::string::npos)
      << e;
}

TEST(Loader, BrokenModuleReportsDlerror) {
  fs::path dir = fs::temp_directory_path() / ("ves-broken-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "ves-broken.so") << std::string(4096, 'x');
  std::string e = loadError({dir});
  fs::remove_all(dir);
  EXPECT_NE(e.find("ves-broken.so: cannot load: "), std::string::npos) << e;
  EXPECT_NE(e.find("header"), std::string::npos) << e;  // dlerror's own words
}

TEST(Loader, ModuleOutsidePluginDirectoriesRefused) {
  plugin::Registry r;
  plugin::Loader l({fs::path(VES_TEST_PLUGINS) / "duplicate"});
  EXPECT_THROW(l.loadModule(fs::path(VES_TEST_PLUGINS) / "wrong-abi" / "ves-wrong-abi.so", r), std::runtime_error);
}

TEST(Params, DefaultsTypesAndLimits) {
  const plugin::PluginInfo& sonar = *registry().find(plugin::Kind::sensor, "sonar-ring");
  open::PluginUse use;
  use.element = "sensor";
  use.label = "obstacle";
  use.plugin = "sonar-ring";
  use.origin = {"s.xml", 9, 3};
  plugin::Params p = plugin::Params::resolve(sonar.params, use, "sensor 'obstacle' (sonar-ring)");
  EXPECT_EQ(p.integer("rays"), 18);
  EXPECT_DOUBLE_EQ(p.real("range"), 72.12);

  auto error = [&](std::vector<std::pair<std::string, std::string>> params) {
    use.parameters = std::move(params);
    try {
      plugin::Params::resolve(sonar.params, use, "sensor 'obstacle' (sonar-ring)");
    } catch (const open::DocumentError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error({{"range", "-1"}}), "s.xml:9:3: sensor 'obstacle' (sonar-ring): parameter 'range' must be >= 0, got -1");
  EXPECT_NE(error({{"rays", "2.5"}}).find("parameter 'rays' must be an integer"), std::string::npos);
  EXPECT_NE(error({{"rayz", "3"}}).find("has no parameter 'rayz' (did you mean 'rays'?); its parameters are: rays, range"),
            std::string::npos);
  EXPECT_NE(error({{"zzzzzzz", "3"}}).find("has no parameter 'zzzzzzz'; its parameters are: rays, range"), std::string::npos)
      << "a name far from every parameter gets no suggestion";
}

// A controller reaches its agent's devices only: the context it is given has
// no World and no world plugin to reach around them.
template <class C> concept SeesTheWorld = requires(C c) { c.world; };
template <class C> concept SeesTheWorldPlugin = requires(C c) { c.worldPlugin; };
static_assert(!SeesTheWorld<plugin::ControlContext> && !SeesTheWorldPlugin<plugin::ControlContext>);
static_assert(SeesTheWorld<plugin::SenseContext>, "the concepts do detect a member");

TEST(Simulation, EveryAgentHasItsWorldsDevicesAndAScenarioDeviceReplacesOne) {
  plugin::Simulation sim(thesis({"agents.count=2"}), registry());
  const plugin::Agent& a = sim.agents()[0];
  EXPECT_NE(a.sensor<plugin::PositioningSensor>("position"), nullptr);
  EXPECT_NE(a.actuator<plugin::HolonomicActuator>("drive"), nullptr);
  EXPECT_NE(a.actuator<plugin::Actuator>("gripper"), nullptr);
  EXPECT_EQ(a.actuator<plugin::DifferentialDriveActuator>("drive"), nullptr) << "the drive is holonomic";
  // Bound at bind(): the positioning sensor reads the body's start pose.
  const core::Vec2 at = a.position(sim.world());
  EXPECT_EQ(a.sensor<plugin::PositioningSensor>("position")->position().x, at.x);
  EXPECT_EQ(a.sensor<plugin::PositioningSensor>("position")->position().y, at.y);
}

TEST(Simulation, BuildsTheThesisCase) {
  plugin::Simulation sim(thesis({"agents.count=3"}), registry());
  EXPECT_EQ(sim.agents().size(), 3u);
  EXPECT_EQ(tests::metricNow(sim, "blocks_total"), 24);
  EXPECT_EQ(tests::metricNow(sim, "blocks_placed"), 0);
  EXPECT_EQ(tests::metricNow(sim, "time_to_completion"), -1) << "no value before completion";
  for (int i = 0; i < 10; ++i) sim.step();
  EXPECT_EQ(sim.state().frame, 10u);
}

TEST(Simulation, ControllerMissingASensorIsAClearError) {
  open::Scenario s = thesis();
  s.groups[0].sensors.erase(s.groups[0].sensors.begin() + 4);  // perimeter
  try {
    plugin::Simulation sim(s, registry());
    FAIL();
  } catch (const open::DocumentError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("controller (builder): controller 'builder' needs a sensor labelled 'perimeter'"), std::string::npos) << m;
  }
}

TEST(Simulation, BadPluginParameterFailsBeforeBuilding) {
  open::Scenario s = thesis({"agents.sensor[block].range=-5"});
  try {
    plugin::Simulation sim(s, registry());
    FAIL();
  } catch (const open::DocumentError& e) {
    EXPECT_NE(std::string(e.what()).find("sensor 'block' (colour-detector): parameter 'range' must be >= 0, got -5"),
              std::string::npos)
        << e.what();
  }
}

TEST(Simulation, BadColourNamesTheSensor) {
  open::Scenario s = thesis({"agents.sensor[block].colour=octarine"});
  try {
    plugin::Simulation sim(s, registry());
    FAIL();
  } catch (const open::DocumentError& e) {
    EXPECT_NE(std::string(e.what()).find("sensor 'block' (colour-detector): colour 'octarine'"), std::string::npos) << e.what();
  }
}

// With several groups each group's parameters have paths of their own (the
// web view's form lists them), and each sets only its group's attribute.
TEST(ParameterCatalogue, EachGroupHasItsOwnPaths) {
  static open::DocumentReader reader(open::defaultSchemaFile());
  const open::Element tree = reader.readFile(std::string(VES_SOURCE_DIR) + "/xml/scenarios/thesis-mixed.xml", "scenario");
  std::map<std::string, std::string> byPath;
  for (const auto& p : plugin::settableParameters(tree, registry())) byPath[p.path] = p.value;
  EXPECT_EQ(byPath.at("agents[far].sensor[block].range"), "70");
  EXPECT_EQ(byPath.at("agents[near].sensor[block].range"), "20");
  EXPECT_EQ(byPath.count("agents.sensor[block].range"), 0u);
  open::Element changed = tree;
  open::applyAssignment(reader, changed, "agents[near].sensor[block].range=30");
  const open::Scenario s = open::Scenario::fromElement(changed);
  EXPECT_EQ(*s.groups[0].sensors[1].parameter("range"), "70");
  EXPECT_EQ(*s.groups[1].sensors[1].parameter("range"), "30");
}

// Every listed path addresses the attribute it names: setting each to a value
// of its type changes exactly that attribute, and the scenario still builds.
TEST(ParameterCatalogue, EveryPathSetsItsOwnAttribute) {
  static open::DocumentReader reader(open::defaultSchemaFile());
  const open::Element tree = reader.readFile(std::string(VES_SOURCE_DIR) + "/xml/scenarios/thesis-testcase.xml", "scenario");
  const auto list = plugin::settableParameters(tree, registry());
  std::map<std::string, std::string> byPath;
  for (const auto& p : list) byPath[p.path] = p.value;
  EXPECT_EQ(byPath.at("agents.count"), "24");
  EXPECT_EQ(byPath.at("agents.sensor[block].range"), "70");
  EXPECT_EQ(byPath.at("agents.sensor[obstacle].rays"), "18");
  EXPECT_EQ(byPath.at("structure.hop-latency"), "0");
  EXPECT_EQ(byPath.at("agents.avoidance.mode"), "2008");  // absent from the file: the plugin's default
  EXPECT_EQ(byPath.size(), list.size()) << "a path listed twice";
  for (const auto& p : list) {
    open::Element changed = tree;
    open::applyAssignment(reader, changed, p.path + "=" + p.value);
    const open::Element* e = open::findElement(changed, open::ParameterPath::parse(p.path));
    ASSERT_NE(e, nullptr) << p.path;
    EXPECT_EQ(e->attributeOr(p.spec.name, ""), p.value) << p.path;
    EXPECT_NO_THROW(plugin::Simulation(open::Scenario::fromElement(changed), registry())) << p.path;
  }
  const open::Element doc = plugin::parametersDocument("thesis-testcase", list);
  EXPECT_NO_THROW(reader.readString(open::toXml(doc), "parameters", "parameters"));
}

// Bullet's state saved and loaded back into the same world (every body out
// and in again, the broadphase and contacts rebuilt from the bytes) steps on
// exactly as the world that was left alone.
TEST(PhysicsCheckpoint, ReloadedWorldStepsOnBitForBit) {
  // A crowded world, where agents shove each other and the blocks all the time.
  for (std::uint64_t frame : {300u, 777u, 1200u}) {
    plugin::Simulation a(thesis({"run.seed=2", "agents.count=200"}), registry()), b(thesis({"run.seed=2", "agents.count=200"}), registry());
    // From the frame on, the first moment bodies touch: contacts with their
    // warm-start impulses must come back too.
    std::uint64_t f = 0;
    while (f < frame || a.world().physics().contactPoints() == 0) a.step(), b.step(), ++f;
    ASSERT_LT(f, frame + 20000);
    ASSERT_EQ(a.world().physics().checkpointProblem(), "");
    const std::string bytes = a.world().physics().saveState();
    a.world().physics().loadState(bytes);
    EXPECT_EQ(a.world().physics().contactPoints(), b.world().physics().contactPoints());
    EXPECT_TRUE(a.world().physics().saveState() == bytes) << "saved again at once: the same bytes";
    for (int i = 0; i < 600; ++i) a.step(), b.step();
    const auto& ea = a.world().entities();
    const auto& eb = b.world().entities();
    int differ = 0;
    for (core::EntityId id = 0; id < ea.size(); ++id)
      differ += ea[id].box.x != eb[id].box.x || ea[id].box.y != eb[id].box.y || ea[id].box.yaw != eb[id].box.yaw;
    EXPECT_EQ(differ, 0) << "from frame " << frame;
    EXPECT_EQ(tests::metricNow(a, "blocks_placed"), tests::metricNow(b, "blocks_placed"));
  }
}

// A world restored from a checkpoint at frame F continues exactly as the one
// that was never stopped: every entity's pose and the event log, at the end.
TEST(Checkpoint, RestoredWorldContinuesExactly) {
  static open::DocumentReader reader(open::defaultSchemaFile());
  for (const char* file : {"thesis-testcase.xml", "cross-41.xml"}) {
    const open::Scenario sc = open::loadScenario(reader, std::string(VES_SOURCE_DIR) + "/xml/scenarios/" + file, {"run.seed=3"});
    for (std::uint64_t f : {1u, 700u, 2100u}) {
      plugin::Simulation a(sc, registry());
      for (std::uint64_t i = 0; i < f; ++i) a.step();
      ASSERT_EQ(plugin::checkpointProblem(a), "");
      const open::Element doc = plugin::saveCheckpoint(a, sc.toElement());
      const open::Element parsed = reader.readString(open::toXml(doc), "checkpoint", "checkpoint");
      open::Scenario again = open::Scenario::fromElement(plugin::checkpointScenario(parsed));
      again.directory = sc.directory;
      plugin::Simulation b(again, registry());
      plugin::restoreCheckpoint(b, parsed);
      EXPECT_EQ(b.frame(), f);
      for (int i = 0; i < 3000 && !a.completed(); ++i) a.step(), b.step();
      EXPECT_EQ(a.frame(), b.frame()) << file << " from " << f;
      int differ = 0;
      for (core::EntityId id = 0; id < a.world().entities().size(); ++id) {
        const auto &ea = a.world().entities()[id].box, &eb = b.world().entities()[id].box;
        differ += ea.x != eb.x || ea.y != eb.y || ea.yaw != eb.yaw;
      }
      EXPECT_EQ(differ, 0) << file << " from " << f;
      ASSERT_EQ(a.world().log().events().size(), b.world().log().events().size()) << file << " from " << f;
      for (std::size_t k = 0; k < a.world().log().events().size(); ++k)
        EXPECT_EQ(a.world().log().events()[k].frame, b.world().log().events()[k].frame);
    }
  }
}
