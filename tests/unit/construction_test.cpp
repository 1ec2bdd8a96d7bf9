#include <gtest/gtest.h>

#include <random>

#include "ves/construction/build_order.h"
#include "ves/construction/shape.h"
#include "ves/construction/structure.h"
#include "ves/plugin/loader.h"
#include "ves/plugin/registry.h"

using namespace ves;
using construction::Cell;
using construction::Face;
using construction::BuildOrder;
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

std::unique_ptr<construction::Structure> structurePlugin(const std::string& label,
                                                         std::vector<std::pair<std::string, std::string>> params = {}) {
  static plugin::Registry reg = [] {
    plugin::Registry r;
    plugin::Loader(plugin::Loader::defaultDirectories()).loadAll(r);
    return r;
  }();
  const plugin::PluginInfo* info = reg.findPart("structure", label);
  open::PluginUse use;
  use.element = "structure";
  use.plugin = label;
  use.parameters = std::move(params);
  auto p = info->create(plugin::Params::resolve(info->params, use, "structure"));
  auto* s = dynamic_cast<construction::Structure*>(p.release());
  return std::unique_ptr<construction::Structure>(s);
}

std::unique_ptr<construction::Structure> communicatingBlocks(std::int64_t latency = 0) {
  return structurePlugin("communicating-blocks", {{"hop-latency", std::to_string(latency)}});
}

void start(construction::Structure& s, const Shape& shape, int agents = 1, double misread = 0) {
  static const core::SeedSequence seeds(7);
  s.start({shape, seeds, agents, 0, misread});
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
  start(*cb, Shape::fromRows({"#####", "##S##", "#####"}));
  EXPECT_EQ(cb->side({0, 0}, Face::east), SideState::attachable);
  EXPECT_EQ(cb->side({0, 0}, Face::north), SideState::attachable);
  EXPECT_EQ(cb->side({5, 5}, Face::north), SideState::notAttachable);  // no block there
  cb->attached({1, 0}, 0, 0);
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
  start(*cb, Shape::fromRows({"###", "#S#", "###"}));
  cb->attached({1, 0}, 0, 0);   // east of the seed
  cb->attached({1, 1}, 0, 0);   // north-east corner
  cb->deliver(0);
  // (-1, 1) via the seed's... not adjacent; (0, 1) sits between (1,1) and (-1,1): fine.
  EXPECT_EQ(cb->side({0, 0}, Face::north), SideState::attachable);
  // Candidate (-1, 0) west of the seed: row y=0 has (0,0) adjacent, fine;
  // its column x=-1: (-1,1) empty then the shape ends: fine.
  EXPECT_EQ(cb->side({0, 0}, Face::west), SideState::attachable);
  // Candidate (1, -1) south of (1,0): column x=1 has (1,0) adjacent: fine.
  EXPECT_EQ(cb->side({1, 0}, Face::south), SideState::attachable);
  EXPECT_THROW(cb->attached({-1, 1}, 0, 0), std::logic_error);  // no attached neighbour to learn from
}

TEST(CommunicatingBlocks, ForbiddenWhenARowWouldBeSplit) {
  auto cb = communicatingBlocks();
  // Shape: a 4 x 2 block. Seed at the west end of the bottom row.
  start(*cb, Shape::fromRows({"####", "S###"}));
  cb->attached({0, 1}, 0, 0);  // above the seed
  cb->attached({1, 1}, 0, 0);
  cb->attached({2, 1}, 0, 0);
  cb->attached({3, 1}, 0, 0);  // the whole top row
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
  start(*cb, Shape::fromRows({"S####"}));
  cb->attached({1, 0}, 0, 0);
  cb->attached({2, 0}, 10, 0);
  cb->attached({3, 0}, 20, 0);  // (2,0) hears of it at 22, the seed three hops later
  cb->deliver(21);
  EXPECT_EQ(cb->side({2, 0}, Face::east), SideState::attachable);  // stale: (3,0) not heard of yet
  cb->deliver(22);
  EXPECT_EQ(cb->side({2, 0}, Face::east), SideState::notAttachable);
}

TEST(CommunicatingBlocks, LatencyDelaysWhatABlockKnows) {
  auto cb = communicatingBlocks(5);
  start(*cb, Shape::fromRows({"###", "S##"}));
  cb->attached({1, 0}, 0, 0);
  cb->deliver(0);
  EXPECT_EQ(cb->side({0, 0}, Face::east), SideState::attachable);  // the seed has not heard yet
  cb->deliver(4);
  EXPECT_EQ(cb->side({0, 0}, Face::east), SideState::attachable);
  cb->deliver(5);
  EXPECT_EQ(cb->side({0, 0}, Face::east), SideState::notAttachable);  // now it has
}

namespace {
const std::vector<std::string> kDiamond = {"...#...", "..###..", ".#####.", "###S###", ".#####.", "..###..", "...#..."};
const std::vector<std::string> kCross = {".....##.....", ".....##.....", ".....##.....", "....####....", "############",
                                         "#####S######", "....####....", "....####....", ".....##.....", ".....##....."};
const std::vector<std::string> kBlob = {"..####....", ".######...", "########..", "###S#####.", ".#########", "..######..", "...##....."};

// Fill the shape in a random order allowed by BuildOrder: every prefix must
// keep each row and column one unbroken run (no separation-rule gap) and be
// connected, and the order must reach every cell.
void fillRandomly(const Shape& shape, std::uint64_t seed) {
  const BuildOrder order = BuildOrder::fromShape(shape);
  ASSERT_FALSE(order.problem()) << *order.problem();
  std::vector<char> filled(static_cast<std::size_t>(shape.boxCells()), 0);
  auto isFilled = [&](Cell c) { return shape.contains(c) && filled[static_cast<std::size_t>(shape.index(c))]; };
  filled[static_cast<std::size_t>(shape.index({0, 0}))] = 1;
  std::mt19937_64 rng(seed);
  for (int placed = 1; placed < shape.size(); ++placed) {
    std::vector<Cell> ready;
    for (Cell c : shape.cells()) {
      if (isFilled(c)) continue;
      bool ok = true;
      for (Cell n : order.needs(c)) ok = ok && isFilled(n);
      if (ok) ready.push_back(c);
    }
    ASSERT_FALSE(ready.empty()) << "stuck after " << placed << " cells";
    const Cell c = ready[rng() % ready.size()];
    bool neighbour = false;
    for (Face f : construction::kFaces) neighbour = neighbour || isFilled(c + construction::offset(f));
    ASSERT_TRUE(neighbour) << construction::cellText(c) << " would not touch the structure";
    filled[static_cast<std::size_t>(shape.index(c))] = 1;
    for (Face f : construction::kFaces) {  // no gap beside the new block
      const Cell step = construction::offset(f);
      if (!shape.contains(c + step) || isFilled(c + step)) continue;
      for (Cell n = c + step + step; shape.contains(n); n = n + step)
        ASSERT_FALSE(isFilled(n)) << construction::cellText(c) << " left a gap before " << construction::cellText(n);
    }
  }
}
}  // namespace

TEST(BuildOrder, RandomOrdersItAllowsNeverBreakTheRule) {
  for (const auto* rows : {&kDiamond, &kCross, &kBlob})
    for (std::uint64_t seed = 1; seed <= 30; ++seed) fillRandomly(Shape::fromRows(*rows), seed);
}

TEST(BuildOrder, CellsNeedTheirNeighboursTowardTheSeed) {
  const BuildOrder o = BuildOrder::fromShape(Shape::fromRows(kDiamond));
  EXPECT_TRUE(o.needs({0, 0}).empty());
  ASSERT_EQ(o.needs({2, 0}).size(), 1u);
  EXPECT_EQ(o.needs({2, 0})[0], (Cell{1, 0}));
  ASSERT_EQ(o.needs({1, 1}).size(), 2u);  // (0, 1) in its row, (1, 0) in its column
  EXPECT_EQ(o.needs({1, 1})[0], (Cell{0, 1}));
  EXPECT_EQ(o.needs({1, 1})[1], (Cell{1, 0}));
}

TEST(BlockKinds, InertRobotsKnowNothingBeforeTheSeed) {
  auto inert = structurePlugin("inert");
  EXPECT_THROW(start(*inert, Shape::fromRows(kDiamond)), std::runtime_error);  // seed in the middle: cannot be reached
  start(*inert, Shape::fromRows(kDiamond, std::pair{0, 3}));                   // seed at the west tip
  inert->attached({1, 0}, 1, 0);
  inert->attached({1, 1}, 2, 0);
  inert->touch(0, {1, 0}, 100);  // a block, not the seed: where is it?
  EXPECT_EQ(inert->side(0, {1, 0}, Face::east), SideState::notAttachable);
  inert->touch(0, {0, 0}, 101);  // the seed: from here it counts
  inert->touch(0, {1, 0}, 102);
  inert->touch(0, {1, 1}, 103);
  EXPECT_EQ(inert->side(0, {1, 0}, Face::east), SideState::attachable);  // (2, 0) needs (1, 0): seen
  EXPECT_EQ(inert->side(0, {1, 1}, Face::east), SideState::forbidden);   // (2, 1) needs (2, 0) too: not seen
  inert->touch(0, {1, 0}, 300);  // a new tour: it forgot where it is
  EXPECT_EQ(inert->side(0, {1, 0}, Face::east), SideState::notAttachable);
}

TEST(BlockKinds, LabelledRobotsKnowWhereTheyAreAtAnyBlock) {
  auto labelled = structurePlugin("labelled");
  start(*labelled, Shape::fromRows(kDiamond), 2);
  labelled->attached({1, 0}, 1, 1);
  labelled->touch(0, {1, 0}, 100);
  EXPECT_EQ(labelled->side(0, {1, 0}, Face::east), SideState::attachable);
  EXPECT_EQ(labelled->side(0, {1, 0}, Face::west), SideState::notAttachable);  // the seed: known filled
  EXPECT_EQ(labelled->side(1, {1, 0}, Face::east), SideState::notAttachable);  // agent 1 has not touched it
}

TEST(BlockKinds, RelabelableBlocksPassOneRobotsTourToTheNext) {
  auto relabel = structurePlugin("relabelable");
  start(*relabel, Shape::fromRows(kDiamond), 2);
  relabel->attached({0, 1}, 1, 1);
  relabel->attached({1, 0}, 2, 1);
  relabel->touch(0, {0, 1}, 100);  // agent 0 sees (0, 1) and leaves it in the record of (1, 0)
  relabel->touch(0, {1, 0}, 101);
  relabel->deliver(101);
  relabel->touch(1, {1, 0}, 200);  // agent 1 touches only (1, 0)
  EXPECT_EQ(relabel->side(1, {1, 0}, Face::north), SideState::attachable);  // (1, 1) needs (0, 1) and (1, 0)
  auto labelled = structurePlugin("labelled");
  start(*labelled, Shape::fromRows(kDiamond), 2);
  labelled->attached({0, 1}, 1, 1);
  labelled->attached({1, 0}, 2, 1);
  labelled->touch(1, {1, 0}, 200);
  EXPECT_EQ(labelled->side(1, {1, 0}, Face::north), SideState::forbidden);  // labels alone do not tell it
}

TEST(OrderedHoles, BuildsRingsFramesAndLettersInEveryRandomOrder) {
  // start() fills the blueprint in order-checks random orders the rule
  // allows and throws if one gets stuck.
  for (const std::vector<std::string>& rows :
       {std::vector<std::string>{"#########", "#########", "#########", "###...###", "###...###", "###...###", "#########",
                                 "#########", "S########"},
        std::vector<std::string>{"#############", "#############", "##...###...##", "##...###...##", "##...###...##",
                                 "#############", "S############"},
        std::vector<std::string>{"..#####..", ".#######.", "###...###", "###...###", "#########", "#########", "###...###",
                                 "###...###", "###...###", "S##...###"}}) {
    auto holes = structurePlugin("ordered-holes", {{"order-checks", "300"}});
    EXPECT_NO_THROW(start(*holes, Shape::fromRows(rows)));
  }
}

TEST(OrderedHoles, NeverShutsAHoleWithAnEmptyCellBesideIt) {
  auto holes = structurePlugin("ordered-holes");
  // A 7 x 7 ring with a 3 x 3 hole at x, y in 2..4; seed at the bottom-left.
  const Shape ring = Shape::fromRows({"#######", "#######", "##...##", "##...##", "##...##", "#######", "S######"});
  start(*holes, ring);
  EXPECT_EQ(ring.holes().size(), 9u);
  int frame = 1;
  for (Cell c : ring.cells())
    if (!(c == Cell{0, 0}) && !(c == Cell{5, 3}) && !(c == Cell{3, 5})) holes->attached(c, static_cast<std::uint64_t>(frame++), 0);
  // (3, 5) is the last way into the hole; (5, 3), beside the hole, is still empty: shutting it in is refused.
  EXPECT_EQ(holes->side({2, 5}, Face::east), SideState::forbidden);
  holes->attached({5, 3}, 100, 0);
  EXPECT_EQ(holes->side({2, 5}, Face::east), SideState::attachable);
}
