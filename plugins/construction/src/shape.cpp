#include "ves/construction/shape.h"

#include <deque>
#include <stdexcept>

#include "ves/construction/site.h"

namespace ves::construction {

const char* faceName(Face f) {
  static const char* n[] = {"east", "north", "west", "south"};
  return n[static_cast<int>(f)];
}

const char* sideStateName(SideState s) {
  static const char* n[] = {"not-attachable", "attachable", "forbidden"};
  return n[static_cast<int>(s)];
}

Site::~Site() = default;

std::string cellText(Cell c) {
  std::string s = "(";  // appended piecewise: GCC 12 warns falsely (-Wrestrict) on "(" + to_string
  s += std::to_string(c.x);
  s += ", ";
  s += std::to_string(c.y);
  s += ')';
  return s;
}

Shape Shape::fromRows(const std::vector<std::string>& rows, std::optional<std::pair<int, int>> seedOverride) {
  if (rows.empty()) throw std::invalid_argument("the shape has no rows");
  // Larger than any arena VES builds (4000 ft); also keeps width x height in range.
  constexpr std::size_t kMaxSide = 4096;
  if (rows.size() > kMaxSide) throw std::invalid_argument("the shape has more than 4096 rows");
  for (const std::string& row : rows)
    if (row.size() > kMaxSide) throw std::invalid_argument("a shape row is longer than 4096 cells");
  std::optional<std::pair<int, int>> seed = seedOverride;
  int seeds = 0;
  for (int r = 0; r < static_cast<int>(rows.size()); ++r)
    for (int c = 0; c < static_cast<int>(rows[static_cast<std::size_t>(r)].size()); ++c) {
      char ch = rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
      if (ch != '#' && ch != 'S' && ch != '.')
        throw std::invalid_argument("row " + std::to_string(r + 1) + ", column " + std::to_string(c + 1) +
                                    ": unexpected '" + std::string(1, ch) + "' (use '#', 'S' or '.')");
      if (ch == 'S') {
        ++seeds;
        if (!seedOverride) seed = {c, r};
      }
    }
  if (!seedOverride && seeds == 0) throw std::invalid_argument("the shape has no seed cell: mark it 'S'");
  if (!seedOverride && seeds > 1) throw std::invalid_argument("the shape has " + std::to_string(seeds) + " seed cells; it needs exactly one 'S'");
  auto [sc, sr] = *seed;
  auto at = [&](int c, int r) -> char {
    if (r < 0 || r >= static_cast<int>(rows.size())) return '.';
    const std::string& row = rows[static_cast<std::size_t>(r)];
    return c >= 0 && c < static_cast<int>(row.size()) ? row[static_cast<std::size_t>(c)] : '.';
  };
  if (at(sc, sr) == '.')
    throw std::invalid_argument("the seed cell (column " + std::to_string(sc + 1) + ", row " + std::to_string(sr + 1) +
                                ") is outside the shape");
  Shape s;
  bool any = false;
  for (int r = 0; r < static_cast<int>(rows.size()); ++r)
    for (int c = 0; c < static_cast<int>(rows[static_cast<std::size_t>(r)].size()); ++c) {
      if (at(c, r) == '.') continue;
      Cell cell{c - sc, sr - r};
      if (!any) s.min_ = s.max_ = cell;
      any = true;
      s.min_ = {std::min(s.min_.x, cell.x), std::min(s.min_.y, cell.y)};
      s.max_ = {std::max(s.max_.x, cell.x), std::max(s.max_.y, cell.y)};
      s.cells_.push_back(cell);
    }
  s.width_ = s.max_.x - s.min_.x + 1;
  s.height_ = s.max_.y - s.min_.y + 1;
  s.mask_.assign(static_cast<std::size_t>(s.width_ * s.height_), 0);
  for (Cell c : s.cells_) s.mask_[static_cast<std::size_t>(s.index(c))] = 1;
  return s;
}

int Shape::index(Cell c) const {
  if (c.x < min_.x || c.y < min_.y || c.x > max_.x || c.y > max_.y) return -1;
  return (c.y - min_.y) * width_ + (c.x - min_.x);
}

Cell Shape::cellAt(int i) const { return {min_.x + i % width_, min_.y + i / width_}; }

// Cells of the bounding box reached from `from` through cells whose mask is
// `filled` (shape cells, or empty ones), by index.
std::vector<char> Shape::flood(std::vector<Cell> from, bool filled) const {
  std::vector<char> reached(mask_.size(), 0);
  std::deque<Cell> q;
  for (Cell c : from) {
    reached[static_cast<std::size_t>(index(c))] = 1;
    q.push_back(c);
  }
  while (!q.empty()) {
    const Cell c = q.front();
    q.pop_front();
    for (Face f : kFaces) {
      const Cell n = c + offset(f);
      const int i = index(n);
      if (i >= 0 && bool(mask_[static_cast<std::size_t>(i)]) == filled && !reached[static_cast<std::size_t>(i)]) {
        reached[static_cast<std::size_t>(i)] = 1;
        q.push_back(n);
      }
    }
  }
  return reached;
}

std::vector<Cell> Shape::holes() const {
  // Flood the empty cells from the bounding box's border; what is left is enclosed.
  std::vector<Cell> border;
  for (int i = 0; i < static_cast<int>(mask_.size()); ++i) {
    const Cell c = cellAt(i);
    if ((c.x == min_.x || c.x == max_.x || c.y == min_.y || c.y == max_.y) && !mask_[static_cast<std::size_t>(i)]) border.push_back(c);
  }
  const std::vector<char> outside = flood(border, false);
  std::vector<Cell> enclosed;
  for (int i = 0; i < static_cast<int>(mask_.size()); ++i)
    if (!mask_[static_cast<std::size_t>(i)] && !outside[static_cast<std::size_t>(i)]) enclosed.push_back(cellAt(i));
  return enclosed;
}

std::optional<std::string> Shape::problem(bool holesAllowed) const {
  // 4-connected from the seed.
  const std::vector<char> seen = flood({Cell{0, 0}}, true);
  for (Cell c : cells_)
    if (!seen[static_cast<std::size_t>(index(c))]) return "cell " + cellText(c) + " is not 4-connected to the seed";

  if (!holesAllowed)
    if (const std::vector<Cell> h = holes(); !h.empty()) return "the shape has a hole at cell " + cellText(h.front());

  // Concavities at least two cells wide: no single empty cell between two
  // shape cells in a row or a column (an agent could not slot a block there).
  for (int i = 0; i < static_cast<int>(mask_.size()); ++i) {
    if (mask_[static_cast<std::size_t>(i)]) continue;
    Cell c = cellAt(i);
    if ((contains(c + Cell{1, 0}) && contains(c + Cell{-1, 0})) ||
        (contains(c + Cell{0, 1}) && contains(c + Cell{0, -1})))
      return "one-cell-wide gap at cell " + cellText(c) + "; concavities must be at least two cells wide";
  }
  return std::nullopt;
}

}  // namespace ves::construction
