#include <gtest/gtest.h>

#include <chrono>
#include <fstream>

#include "ves/open/command.h"
#include "ves/open/document_error.h"
#include "ves/open/document_reader.h"
#include "ves/open/parameter_path.h"
#include "ves/open/result.h"
#include "ves/open/scenario.h"
#include "ves/open/scenario_loader.h"
#include "ves/open/state.h"
#include "ves/open/sweep.h"
#include "ves/open/xml_writer.h"

using namespace ves::open;

namespace {

const DocumentReader& reader() {
  static DocumentReader r(defaultSchemaFile());
  return r;
}

std::string scenarioPath() { return std::string(VES_SOURCE_DIR) + "/xml/scenarios/thesis-testcase.xml"; }

// The error a document gets, or "" if it is accepted.
std::string errorOf(const std::string& text) {
  try {
    reader().readString(text, "doc.xml");
  } catch (const DocumentError& e) {
    return e.what();
  }
  return "";
}

const char* kMinimal = R"(<scenario name="s">
  <run seed="3"/>
  <world plugin="construction"/>
  <blocks count="4"/>
  <shape><row>S#</row></shape>
  <agents count="1"><controller plugin="builder"/></agents>
</scenario>)";

}  // namespace

TEST(Scenario, RoundTripsThroughXml) {
  Scenario s = loadScenario(reader(), scenarioPath());
  EXPECT_EQ(s.name, "thesis-testcase");
  EXPECT_EQ(s.groups[0].count, 24);
  ASSERT_EQ(s.groups[0].sensors.size(), 5u);
  Scenario back = Scenario::fromElement(reader().readString(toXml(s.toElement()), "round-trip"));
  EXPECT_EQ(s, back);
  back.groups[0].count = 3;
  EXPECT_FALSE(s == back);
}

TEST(Scenario, VariationsAndBroadphaseRoundTrip) {
  std::string text = kMinimal;
  text.replace(text.find("<run seed=\"3\"/>"), 15, "<run seed=\"3\" broadphase=\"dynamic-tree\" physics-regions=\"4\"/>");
  text.replace(text.find("</agents>"), 9,
               "<vary first=\"0\" last=\"0\" path=\"sensor[block].range\" value=\"10\"/>"
               "<vary first=\"0\" path=\"controller.speed\" value=\"3\"/></agents>");
  Scenario s = Scenario::fromElement(reader().readString(text, "vary.xml"));
  EXPECT_EQ(s.run.broadphase, "dynamic-tree");
  EXPECT_EQ(s.run.physicsRegions, 4);
  ASSERT_EQ(s.groups[0].variations.size(), 2u);
  EXPECT_EQ(s.groups[0].variations[0].element, "sensor");
  EXPECT_EQ(s.groups[0].variations[0].label, "block");
  EXPECT_EQ(s.groups[0].variations[0].parameter, "range");
  EXPECT_EQ(s.groups[0].variations[1].element, "controller");
  EXPECT_EQ(s.groups[0].variations[1].last, 0);  // last defaults to first
  Scenario back = Scenario::fromElement(reader().readString(toXml(s.toElement()), "round-trip"));
  EXPECT_EQ(s, back);
  EXPECT_EQ(back.run.physicsRegions, 4);
  // The schema refuses a path that names no plugin element.
  std::string bad = text;
  bad.replace(bad.find("controller.speed"), 16, "body.speed");
  EXPECT_NE(errorOf(bad).find("path"), std::string::npos) << errorOf(bad);
}

// legacy-range: at the range axis's first value, agents 0..N-2 keep the kept
// range; elsewhere, and with one agent, the run is the plain sweep's.
TEST(Sweep, LegacyRangeGivesOlderAgentsTheKeptRange) {
  const std::string text = std::string("<sweep name=\"a\" legacy-range=\"newest-agent\" legacy-kept=\"70\">") + kMinimal +
                           "<axis path=\"agents.count\"><value>1</value><value>3</value></axis>"
                           "<axis path=\"agents.sensor[block].range\"><value>10</value><value>20</value></axis></sweep>";
  std::string withSensor = text;
  withSensor.replace(withSensor.find("</agents>"), 9, "<sensor label=\"block\" plugin=\"colour-detector\"/></agents>");
  Sweep sw = Sweep::fromElement(reader().readString(withSensor, "legacy.xml"));
  Sweep plain = sw;
  plain.legacyRange.clear();
  plain.legacyKept.clear();
  int varied = 0;
  for (const SweepRun& r : sw.expand()) {
    const Scenario s = Scenario::fromElement(sw.runScenario(r));
    const Scenario p = Scenario::fromElement(plain.runScenario(r));
    if (r.values[0] == "3" && r.values[1] == "10") {
      ++varied;
      ASSERT_EQ(s.groups[0].variations.size(), 1u);
      EXPECT_EQ(s.groups[0].variations[0].first, 0);
      EXPECT_EQ(s.groups[0].variations[0].last, 1);
      EXPECT_EQ(s.groups[0].variations[0].label, "block");
      EXPECT_EQ(s.groups[0].variations[0].value, "70");
    } else {
      EXPECT_EQ(s, p) << r.values[0] << " agents, range " << r.values[1];
    }
  }
  EXPECT_EQ(varied, 1);
  EXPECT_NE(sw.id(), plain.id());  // the database keeps them apart
  std::string noSensorAxis = withSensor;
  noSensorAxis.replace(noSensorAxis.find("<axis path=\"agents.sensor"), std::string::npos, "</sweep>");
  try {
    Sweep::fromElement(reader().readString(noSensorAxis, "bad.xml"));
    ADD_FAILURE() << "legacy-range without a sensor axis was accepted";
  } catch (const DocumentError& e) {
    EXPECT_NE(std::string(e.what()).find("needs one axis on agents.count and one on an agents.sensor"), std::string::npos) << e.what();
  }
}

TEST(Scenario, SetPathsChangeAttributes) {
  Scenario s = loadScenario(reader(), scenarioPath(), {"agents.count=7", "agents.sensor[block].range=12.5", "run.seed=9"});
  EXPECT_EQ(s.groups[0].count, 7);
  EXPECT_EQ(s.run.seed, 9u);
  EXPECT_EQ(*s.groups[0].sensors[1].parameter("range"), "12.5");
}

TEST(Scenario, UnknownSetPathNamesWhatIsThere) {
  try {
    loadScenario(reader(), scenarioPath(), {"agents.sensor[blok].range=5"});
    FAIL();
  } catch (const DocumentError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("--set agents.sensor[blok].range=5"), std::string::npos) << m;
    EXPECT_NE(m.find("sensor[block]"), std::string::npos) << m;
  }
}

TEST(Scenario, SetValuesAreSchemaChecked) {
  EXPECT_THROW(loadScenario(reader(), scenarioPath(), {"agents.count=-2"}), DocumentError);
  EXPECT_THROW(loadScenario(reader(), scenarioPath(), {"run.frames-max=lots"}), DocumentError);
  EXPECT_THROW(loadScenario(reader(), scenarioPath(), {"agents.colour=red"}), DocumentError);
  EXPECT_THROW(loadScenario(reader(), scenarioPath(), {"nonsense"}), DocumentError);
}

TEST(Command, RoundTripsEveryValueType) {
  Command c;
  c.name = "load";
  c.add("frames", std::int64_t{-42}).add("range", 12.25).add("path", std::string("a <&> b")).add("on", true);
  c.add("scenario", reader().readString(kMinimal, "inline"));
  Element e = c.toElement();
  Command back = Command::fromElement(reader().readString(toXml(e), "cmd", "command"));
  EXPECT_EQ(c, back);
  EXPECT_EQ(std::get<std::int64_t>(*back.find("frames")), -42);
  EXPECT_EQ(std::get<double>(*back.find("range")), 12.25);
  EXPECT_EQ(std::get<std::string>(*back.find("path")), "a <&> b");
}

TEST(Command, NestedDocumentMustBeValid) {
  std::string bad = R"(<command name="load"><data name="s"><document><scenario name="x"/></document></data></command>)";
  EXPECT_NE(errorOf(bad), "");
  std::string foreign = R"(<command name="load"><data name="s"><document><html/></document></data></command>)";
  EXPECT_NE(errorOf(foreign), "");
}

TEST(State, RoundTrips) {
  State s;
  s.scenario = "x";
  s.frame = 1234;
  s.running = true;
  s.progress = "3 of 24 blocks placed";
  s.groups = {{"builders", 2}, {"wanderers", 1}};
  s.metrics = {{"blocks_placed", "blocks", 3, {2, 1}, {2, std::nullopt, 1}}, {"time_to_completion", "frames", std::nullopt, {}, {}}};
  s.agents.push_back({0, 1, 1.5, -2.25, "build"});
  State back = State::fromElement(reader().readString(toXml(s.toElement()), "state", "state"));
  EXPECT_EQ(s, back);
}

TEST(Result, RoundTrips) {
  Result r;
  r.scenario = "x";
  r.seed = 77;
  r.frames = 2108;
  r.completed = false;
  r.reason = "frame limit";
  r.wallSeconds = 0.375;
  r.groups = {{"", 3}};
  r.metrics = {{"blocks_placed", "blocks", 4, {4}, {1, 0, 3}}, {"share", "", 0.125, {}, {}}};
  Result back = Result::fromElement(reader().readString(toXml(r.toElement()), "result", "result"));
  EXPECT_EQ(r, back);
}

// One test per class of schema error: each names file:line:col.
TEST(SchemaErrors, Malformed) {
  std::string e = errorOf("<scenario name=\"s\">\n  <run>\n</scenario>");
  EXPECT_EQ(e.rfind("doc.xml:3:", 0), 0u) << e;
}

TEST(SchemaErrors, UnknownElement) {
  std::string doc = kMinimal;
  doc.insert(doc.find("<blocks"), "<gravity value=\"1\"/>\n  ");
  std::string e = errorOf(doc);
  EXPECT_EQ(e.rfind("doc.xml:4:", 0), 0u) << e;
  EXPECT_NE(e.find("gravity"), std::string::npos) << e;
}

TEST(SchemaErrors, MissingRequiredAttribute) {
  std::string doc = kMinimal;
  doc.replace(doc.find(" count=\"4\""), 10, "");
  std::string e = errorOf(doc);
  EXPECT_EQ(e.rfind("doc.xml:4:", 0), 0u) << e;
  EXPECT_NE(e.find("count"), std::string::npos) << e;
}

TEST(SchemaErrors, ValueOutOfRangeNamesTheAttribute) {
  std::string doc = kMinimal;
  doc.replace(doc.find("count=\"4\""), 9, "count=\"-4\"");
  std::string e = errorOf(doc);
  EXPECT_EQ(e.rfind("doc.xml:4:", 0), 0u) << e;
  EXPECT_NE(e.find("attribute 'count' of <blocks>"), std::string::npos) << e;
}

TEST(SchemaErrors, WrongType) {
  std::string doc = kMinimal;
  doc.replace(doc.find("seed=\"3\""), 8, "seed=\"three\"");
  std::string e = errorOf(doc);
  EXPECT_EQ(e.rfind("doc.xml:2:", 0), 0u) << e;
  EXPECT_NE(e.find("attribute 'seed' of <run>"), std::string::npos) << e;
}

TEST(SchemaErrors, NotANumberRefused) {
  std::string doc = kMinimal;
  doc.replace(doc.find("<blocks count=\"4\"/>"), 19, "<blocks count=\"4\" mass=\"NaN\"/>");
  EXPECT_NE(errorOf(doc), "");
}

TEST(SchemaErrors, PluginGivenAsPathRefused) {
  std::string doc = kMinimal;
  doc.replace(doc.find("plugin=\"builder\""), 16, "plugin=\"/tmp/evil.so\"");
  std::string e = errorOf(doc);
  EXPECT_NE(e.find("attribute 'plugin' of <controller>"), std::string::npos) << e;
}

TEST(SchemaErrors, WrongRootForExpectedType) {
  EXPECT_THROW(reader().readString(kMinimal, "doc.xml", "command"), DocumentError);
}

TEST(Attacks, ExternalEntityRefusedWithoutReadingIt) {
  std::string doc = "<?xml version=\"1.0\"?>\n<!DOCTYPE scenario [<!ENTITY x SYSTEM \"file:///etc/passwd\">]>\n<scenario name=\"&x;\"/>";
  std::string e = errorOf(doc);
  EXPECT_EQ(e.rfind("doc.xml:2:", 0), 0u) << e;
  EXPECT_NE(e.find("DOCTYPE"), std::string::npos) << e;
  EXPECT_EQ(e.find("root:"), std::string::npos) << e;  // nothing of the file leaked into the message
}

TEST(Attacks, EntityExpansionBombRefusedFast) {
  std::string doc = "<?xml version=\"1.0\"?>\n<!DOCTYPE lolz [<!ENTITY a \"aaaaaaaaaa\">";
  for (int i = 1; i < 10; ++i)
    doc += "<!ENTITY " + std::string(1, char('a' + i)) + " \"" + std::string(10, '&') + "\">";
  doc += "]>\n<scenario name=\"&j;\"/>";
  auto t0 = std::chrono::steady_clock::now();
  EXPECT_NE(errorOf(doc).find("DOCTYPE"), std::string::npos);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));  // a hang guard, not a timing test
}

TEST(Attacks, SchemaLocationIsIgnored) {
  std::string doc = kMinimal;
  doc.replace(doc.find("<scenario name=\"s\">"), 19,
              "<scenario xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" xsi:noNamespaceSchemaLocation=\"http://example.invalid/x.xsd\" name=\"s\">");
  EXPECT_EQ(errorOf(doc), "");  // validated against VES's own schema, nothing fetched
}

TEST(Attacks, OversizeRefusedBeforeParsing) {
  DocumentReader small(defaultSchemaFile(), 100);
  std::string doc = kMinimal;
  try {
    small.readString(doc, "big.xml");
    FAIL();
  } catch (const DocumentError& e) {
    EXPECT_NE(std::string(e.what()).find("over the limit"), std::string::npos);
  }
}

TEST(Attacks, EmptyAndBinary) {
  EXPECT_NE(errorOf("").find("empty"), std::string::npos);
  EXPECT_NE(errorOf("   \n").find("empty"), std::string::npos);
  std::string bin("\x7f" "ELF\x02\x01\x01\0\0\0", 10);
  EXPECT_NE(errorOf(bin).find("NUL"), std::string::npos);
}

TEST(Attacks, FileErrorsNameTheFile) {
  try {
    reader().readFile("/nonexistent/x.xml");
    FAIL();
  } catch (const DocumentError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/x.xml:", 0), 0u);
  }
}

TEST(ParameterPath, Parses) {
  ParameterPath p = ParameterPath::parse("agents.sensor[block].range");
  ASSERT_EQ(p.elements.size(), 2u);
  EXPECT_EQ(p.elements[1].element, "sensor");
  EXPECT_EQ(p.elements[1].label, "block");
  EXPECT_EQ(p.attribute, "range");
  EXPECT_THROW(ParameterPath::parse("count"), DocumentError);
  EXPECT_THROW(ParameterPath::parse("agents..count"), DocumentError);
  EXPECT_THROW(ParameterPath::parse("agents.sensor[block"), DocumentError);
}

TEST(ParameterPath, AmbiguousWithoutLabel) {
  Element root = reader().readFile(scenarioPath());
  EXPECT_EQ(findElement(root, ParameterPath::parse("agents.sensor.range")), nullptr);
  EXPECT_NE(findElement(root, ParameterPath::parse("agents.sensor[site].range")), nullptr);
}
