#pragma once
// An order of attachment that a robot can check with facts that never go
// stale. In every row and every column of the shape, blocks fill outward from
// one root cell (the segment's cell nearest the seed by paths through the
// shape), so the blocks of a segment are always one unbroken run: the
// separation rule holds by construction. A cell needs its neighbour toward
// the root of its row and its neighbour toward the root of its column; a
// block, once placed, stays, so "these are filled" is true for good, and a
// robot whose knowledge is old or second-hand can never break the rule.
#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "ves/construction/shape.h"

namespace ves::construction {

class BuildOrder {
 public:
  static BuildOrder fromShape(const Shape& shape);

  // Why the order cannot build the shape (cells that need each other), or nothing.
  const std::optional<std::string>& problem() const { return problem_; }
  // The cells that must be filled before `c` may take a block (none for the
  // seed and for cells outside the shape; at most two).
  std::span<const Cell> needs(Cell c) const;

 private:
  std::vector<std::array<Cell, 2>> needs_;  // by shape index
  std::vector<std::uint8_t> count_;
  std::optional<std::string> problem_;
  Shape owned_;
};

}  // namespace ves::construction
