#include <gtest/gtest.h>

#include "ves/construction/shape.h"
#include "ves/construction/structure.h"
#include "ves/plugin/loader.h"
#include "ves/plugin/registry.h"

using namespace ves;
using construction::Cell;
using construction::Face;
using construction::Shape;
using construction::SideState;

namespace {

std::string problemOf(const std::vector<std::string>& rows) {
  try {
    Shape s = Shape::fromRows(rows);
    return s.problem().value_or("");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
}

std::unique_ptr<construction::Structure> communicatingBlocks(std::int64_t latency = 0) {
  static plugin::Registry reg = [] {
    plugin::Registry r;
    plugin::Loader(plugin::Loader::defaultDirectories()).loadAll(r);
    return r;
  }();
  const plugin::PluginInfo* info = reg.find(plugin::Kind::structure, "communicating-blocks");
  open::PluginUse use;
  use.element = "structure";
  use.plugin = "communicating-blocks";
  use.parameters = {{"hop-latency", std::to_string(latency)}};
  auto p = info->create(plugin::Params::resolve(info->params, use, "structure"));
  auto* s = dynamic_cast<construction::Structure*>(p.release());
  return std::unique_ptr<construction::Structure>(s);
}

}  // namespace

TEST(Shape, TheDiamond) {
  Shape s = Shape::fromRows({"...#...", "..###..", ".#####.", "###S###", ".#####.", "..###..", "...#..."});
  EXPECT_EQ(s.size(), 25);
  EXPECT_TRUE(s.contains({0, 0}));
  EXPECT_TRUE(s.contains({3, 0}));
  EXPECT_TRUE(s.contains({0, -3}));
  EXPECT_FALSE(s.contains({2, 2}));
  EXPECT_FALSE(s.problem());
}

TEST(Shape, CoordinatesAreSeedRelativeNorthUp) {
  Shape s = Shape::fromRows({"#..", "S##"});
  EXPECT_TRUE(s.contains({0, 1}));   // the row above the seed is north
  EXPECT_TRUE(s.contains({2, 0}));   // columns to the right are east
  EXPECT_FALSE(s.contains({1, 1}));
}

TEST(Shape, RejectsWhatCannotBeBuilt) {
  EXPECT_NE(problemOf({"###", "#S.", "###", "..."}).find("one-cell-wide"), std::string::npos);  // slot
  EXPECT_NE(problemOf({"####", "#..#", "#..#", "##S#"}).find("hole at cell"), std::string::npos);
  EXPECT_NE(problemOf({"###", "#.#", "#S#"}).find("hole at cell (0, 1)"), std::string::npos);
  EXPECT_NE(problemOf({"S#.#", "####"}).find("one-cell-wide gap at cell (2, 0)"), std::string::npos);
  EXPECT_NE(problemOf({"S#..#"}).find("not 4-connected"), std::string::npos);
  EXPECT_NE(problemOf({"###"}).find("no seed"), std::string::npos);
  EXPECT_NE(problemOf({"S#S"}).find("exactly one"), std::string::npos);
  EXPECT_NE(problemOf({"#x#"}).find("unexpected 'x'"), std::string::npos);
  EXPECT_EQ(problemOf({"S#..##", "######"}), "");  // a two-wide concavity is fine
}

TEST(Shape, SeedOutsideTheShape) {
  EXPECT_THROW(Shape::fromRows({"##.", "S#."}, std::pair{2, 1}), std::invalid_argument);
  EXPECT_NO_THROW(Shape::fromRows({"##.", "S#."}, std::pair{1, 1}));
}

TEST(CommunicatingBlocks, SideStatesAroundTheSeed) {
  auto cb = communicatingBlocks();
  cb->start(Shape::fromRows({"#####", "##S##", "#####"}));
  EXPECT_EQ(cb->side({0, 0}, Face::east), SideState::attachable);
  EXPECT_EQ(cb->side({0, 0}, Face::north), SideState::attachable);
  EXPECT_EQ(cb->side({5, 5}, Face::north), SideState::notAttachable);  // no block there
  cb->attached({1, 0}, 0);
  cb->deliver(0);
  EXPECT_EQ(cb->side({0, 0}, Face::east), SideState::notAttachable);  // has a neighbour now
  EXPECT_EQ(cb->side({1, 0}, Face::east), SideState::attachable);
}

TEST(CommunicatingBlocks, SeparationRuleForbidsGaps) {
  auto cb = communicatingBlocks();
  // A 5 x 1 row: seed in the middle. With (1,0) and (2,0) built east, the
  // west side is free. Attaching at (-2,0) is impossible (no neighbour), but a
  // column: build a 3 x 3 and check that a block cannot go where it would
  // leave an empty shape cell between itself and another block in its row.
  cb->start(Shape::fromRows({"###", "#S#", "###"}));
  cb->attached({1, 0}, 0);   // east of the seed
  cb->attached({1, 1}, 0);   // north-east corner
  cb->deliver(0);
  // (-1, 1) via the seed's... not adjacent; (0, 1) sits between (1,1) and (-1,1): fine.
  EXPECT_EQ(cb->side({0, 0}, Face::north), SideState::attachable);
  // Candidate (-1, 0) west of the seed: row y=0 has (0,0) adjacent, fine;
  // its column x=-1: (-1,1) empty then the shape ends: fine.
  EXPECT_EQ(cb->side({0, 0}, Face::west), SideState::attachable);
  // Candidate (1, -1) south of (1,0): column x=1 has (1,0) adjacent: fine.
  EXPECT_EQ(cb->side({1, 0}, Face::south), SideState::attachable);
  EXPECT_THROW(cb->attached({-1, 1}, 0), std::logic_error);  // no attached neighbour to learn from
}

TEST(CommunicatingBlocks, ForbiddenWhenARowWouldBeSplit) {
  auto cb = communicatingBlocks();
  // Shape: a 4 x 2 block. Seed at the west end of the bottom row.
  cb->start(Shape::fromRows({"####", "S###"}));
  cb->attached({0, 1}, 0);  // above the seed
  cb->attached({1, 1}, 0);
  cb->attached({2, 1}, 0);
  cb->attached({3, 1}, 0);  // the whole top row
  cb->deliver(0);
  // (2, 0) below (2,1): its row y=0 has (1,0) empty then the seed (0,0): a
  // one-cell gap would be left between them -> forbidden.
  EXPECT_EQ(cb->side({2, 1}, Face::south), SideState::forbidden);
  // (1, 0) joins the seed directly -> attachable.
  EXPECT_EQ(cb->side({1, 1}, Face::south), SideState::attachable);
  EXPECT_EQ(cb->side({0, 0}, Face::east), SideState::attachable);
}

TEST(CommunicatingBlocks, NewsTravelsHopByHop) {
  auto cb = communicatingBlocks(2);
  cb->start(Shape::fromRows({"S####"}));
  cb->attached({1, 0}, 0);
  cb->attached({2, 0}, 10);
  cb->attached({3, 0}, 20);  // (2,0) hears of it at 22, the seed three hops later
  cb->deliver(21);
  EXPECT_EQ(cb->side({2, 0}, Face::east), SideState::attachable);  // stale: (3,0) not heard of yet
  cb->deliver(22);
  EXPECT_EQ(cb->side({2, 0}, Face::east), SideState::notAttachable);
}

TEST(CommunicatingBlocks, LatencyDelaysWhatABlockKnows) {
  auto cb = communicatingBlocks(5);
  cb->start(Shape::fromRows({"###", "S##"}));
  cb->attached({1, 0}, 0);
  cb->deliver(0);
  EXPECT_EQ(cb->side({0, 0}, Face::east), SideState::attachable);  // the seed has not heard yet
  cb->deliver(4);
  EXPECT_EQ(cb->side({0, 0}, Face::east), SideState::attachable);
  cb->deliver(5);
  EXPECT_EQ(cb->side({0, 0}, Face::east), SideState::notAttachable);  // now it has
}
