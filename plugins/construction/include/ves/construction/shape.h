#pragma once
// The target shape: an occupancy matrix in structure cells. The seed cell is
// (0, 0); x grows east (matrix columns), y grows north (up the rows).
#include <optional>
#include <string>
#include <vector>

namespace ves::construction {

struct Cell {
  int x = 0, y = 0;
  constexpr Cell operator+(Cell o) const { return {x + o.x, y + o.y}; }
  constexpr Cell operator-(Cell o) const { return {x - o.x, y - o.y}; }
  constexpr bool operator==(const Cell&) const = default;
};

enum class Face : int { east = 0, north = 1, west = 2, south = 3 };
inline constexpr Face kFaces[4] = {Face::east, Face::north, Face::west, Face::south};
constexpr Cell offset(Face f) {
  constexpr Cell o[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  return o[static_cast<int>(f)];
}
constexpr Face opposite(Face f) { return static_cast<Face>((static_cast<int>(f) + 2) % 4); }
// The face 90 degrees clockwise (east -> south): the way to travel with the
// structure on the left when it touches face f.
constexpr Face clockwise(Face f) { return static_cast<Face>((static_cast<int>(f) + 3) % 4); }
const char* faceName(Face f);

class Shape {
 public:
  // rows: top row first; '#' shape, 'S' seed (also shape), '.' empty.
  // seedOverride (column, row from the top-left) replaces an 'S'.
  // Throws std::invalid_argument with a message naming the row/column at fault.
  static Shape fromRows(const std::vector<std::string>& rows,
                        std::optional<std::pair<int, int>> seedOverride = std::nullopt);

  bool contains(Cell c) const { return index(c) >= 0 && mask_[static_cast<std::size_t>(index(c))]; }
  int index(Cell c) const;  // dense index into the bounding box, -1 outside it
  Cell cellAt(int index) const;
  int size() const { return static_cast<int>(cells_.size()); }
  const std::vector<Cell>& cells() const { return cells_; }
  Cell min() const { return min_; }
  Cell max() const { return max_; }
  int boxCells() const { return width_ * height_; }

  // Why the shape cannot be built by Communicating Blocks, or nothing:
  // 4-connected, no holes (unless allowed: a structure plugin that orders
  // its cells for holes), every concavity at least two cells wide.
  std::optional<std::string> problem(bool holesAllowed = false) const;
  // The empty cells of the bounding box that the outside cannot reach.
  std::vector<Cell> holes() const;

 private:
  std::vector<char> flood(std::vector<Cell> from, bool filled) const;

  Cell min_, max_;
  int width_ = 0, height_ = 0;
  std::vector<char> mask_;
  std::vector<Cell> cells_;
};

std::string cellText(Cell c);  // "(x, y)"

}  // namespace ves::construction
