#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ves/core/point_index.h"
#include "ves/core/rng.h"

using namespace ves::core;

namespace {
// What nearest() must give, the slow way: every point, sorted by (distance, id).
std::vector<Neighbour> byHand(const std::vector<Vec2>& pts, Vec2 p, double range, std::size_t most) {
  std::vector<Neighbour> all;
  for (std::uint32_t i = 0; i < pts.size(); ++i) {
    const double d = Vec2{pts[i].x - p.x, pts[i].y - p.y}.length();
    if (d <= range) all.push_back({i, d});
  }
  std::sort(all.begin(), all.end(), [](const Neighbour& a, const Neighbour& b) { return a.distance != b.distance ? a.distance < b.distance : a.id < b.id; });
  if (all.size() > most) all.resize(most);
  return all;
}
void expectSame(const std::vector<Neighbour>& got, const std::vector<Neighbour>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].id, want[i].id) << "rank " << i;
    EXPECT_DOUBLE_EQ(got[i].distance, want[i].distance);
  }
}
}  // namespace

TEST(PointIndex, NearestWithinRangeAsTheSlowWay) {
  Rng rng(7);
  std::vector<Vec2> pts;
  for (int i = 0; i < 2000; ++i) pts.push_back({rng.uniform(-50, 50), rng.uniform(-50, 50)});
  PointIndex index;
  index.rebuild(pts);
  EXPECT_EQ(index.size(), pts.size());
  std::vector<Neighbour> got;
  for (int q = 0; q < 200; ++q) {
    const Vec2 p{rng.uniform(-60, 60), rng.uniform(-60, 60)};
    for (double range : {0.0, 1.5, 6.0, 1e6})
      for (std::size_t most : {std::size_t{1}, std::size_t{17}, std::size_t{5000}}) {
        index.nearest(p, range, most, got);
        expectSame(got, byHand(pts, p, range, most));
      }
  }
}

// Points on a lattice are equally far in fours and eights: the lower ids win ties,
// a point exactly at the range is in it.
TEST(PointIndex, TiesGoToTheLowerIdAndTheRangeIsInclusive) {
  std::vector<Vec2> pts;
  for (int y = -5; y <= 5; ++y)
    for (int x = -5; x <= 5; ++x) pts.push_back({static_cast<double>(x), static_cast<double>(y)});
  std::reverse(pts.begin(), pts.end());
  PointIndex index;
  index.rebuild(pts);
  std::vector<Neighbour> got;
  for (std::size_t most = 1; most <= 30; ++most) {
    index.nearest({0, 0}, 2.0, most, got);
    expectSame(got, byHand(pts, {0, 0}, 2.0, most));
  }
  index.nearest({0, 0}, 1.0, 100, got);
  EXPECT_EQ(got.size(), 5u);  // itself and its four neighbours at exactly 1
}

TEST(PointIndex, EmptyAndRebuilt) {
  PointIndex index;
  std::vector<Neighbour> got{{3, 1}};
  index.nearest({0, 0}, 10, 5, got);
  EXPECT_TRUE(got.empty());
  const std::vector<Vec2> a{{1, 0}, {2, 0}};
  index.rebuild(a);
  index.nearest({0, 0}, 10, 5, got);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].id, 0u);
  const std::vector<Vec2> b{{5, 0}};
  index.rebuild(b);
  index.nearest({0, 0}, 10, 5, got);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_DOUBLE_EQ(got[0].distance, 5);
  index.rebuild({});
  index.nearest({0, 0}, 10, 5, got);
  EXPECT_TRUE(got.empty());
}
