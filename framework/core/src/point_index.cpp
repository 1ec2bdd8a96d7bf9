#include "ves/core/point_index.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <nanoflann.hpp>

namespace ves::core {

namespace {

struct Points {
  std::vector<Vec2> at;
  std::size_t kdtree_get_point_count() const { return at.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return dim == 0 ? at[i].x : at[i].y; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using Tree2 = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Points>, Points, 2, std::uint32_t>;

// nanoflann's KNN set, but bounded by a radius from the start, so a far
// range never makes the search visit points it could not keep.
class WithinRange {
 public:
  using DistanceType = double;
  using IndexType = std::uint32_t;
  WithinRange(double squaredRange, std::size_t most, std::vector<std::pair<double, std::uint32_t>>& found)
      : worst_(squaredRange), most_(most), found_(found) {}
  std::size_t size() const { return found_.size(); }
  bool full() const { return found_.size() == most_; }
  bool addPoint(double d2, std::uint32_t id) {
    const auto at = std::upper_bound(found_.begin(), found_.end(), std::pair{d2, id});
    if (found_.size() == most_) {
      if (at == found_.end()) return true;
      found_.pop_back();
    }
    found_.insert(at, {d2, id});
    // Equal distances stay admissible, so the lower id of a tie can still win.
    if (found_.size() == most_) worst_ = std::nextafter(found_.back().first, std::numeric_limits<double>::infinity());
    return true;
  }
  double worstDist() const { return worst_; }

 private:
  double worst_;
  std::size_t most_;
  std::vector<std::pair<double, std::uint32_t>>& found_;
};

}  // namespace

struct PointIndex::Tree {
  Points points;
  std::unique_ptr<Tree2> index;
};

PointIndex::PointIndex() : tree_(std::make_unique<Tree>()) {}
PointIndex::~PointIndex() = default;
PointIndex::PointIndex(PointIndex&&) noexcept = default;
PointIndex& PointIndex::operator=(PointIndex&&) noexcept = default;

void PointIndex::rebuild(std::span<const Vec2> points) {
  tree_->points.at.assign(points.begin(), points.end());
  if (!tree_->index)
    tree_->index = std::make_unique<Tree2>(2, tree_->points, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  else
    tree_->index->buildIndex();
}

std::size_t PointIndex::size() const { return tree_->points.at.size(); }

void PointIndex::nearest(Vec2 p, double range, std::size_t most, std::vector<Neighbour>& out) const {
  out.clear();
  if (most == 0 || tree_->points.at.empty() || !(range >= 0)) return;
  thread_local std::vector<std::pair<double, std::uint32_t>> found;
  found.clear();
  found.reserve(std::min(most, tree_->points.at.size()));
  // Admits d2 <= range^2 (nanoflann keeps d2 < worst).
  WithinRange set(std::nextafter(range * range, std::numeric_limits<double>::infinity()), most, found);
  const double q[2] = {p.x, p.y};
  tree_->index->findNeighbors(set, q, nanoflann::SearchParams());
  for (const auto& [d2, id] : found) {
    const Vec2 to{tree_->points.at[id].x - p.x, tree_->points.at[id].y - p.y};
    const double d = to.length();
    if (d <= range) out.push_back({id, d});
  }
}

}  // namespace ves::core
