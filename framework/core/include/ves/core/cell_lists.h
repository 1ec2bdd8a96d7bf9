#pragma once
// The ray grid's per-cell entity lists. A ray walk or a view reads many
// cells once each, so a cell's first few ids live in the cell itself (four
// cells to a cache line) and only longer lists continue elsewhere: in a big
// world a list of separately allocated vectors cost two cache misses a cell.
// Order is kept exactly as a vector's (push at the end, erase by moving the
// last id into the gap): rays meeting two entities at one distance take the
// first listed, so the order is part of the results.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "ves/core/entity.h"

namespace ves::core {

class CellLists {
 public:
  explicit CellLists(std::size_t cells = 0) : cells_(cells), overflow_(cells) {}

  std::size_t size() const { return cells_.size(); }
  std::size_t count(std::size_t c) const { return cells_[c].n; }

  // f(id) for each id of cell c, in order.
  template <class F>
  void each(std::size_t c, F&& f) const {
    const Cell& x = cells_[c];
    const std::uint32_t n = x.n, k = std::min(n, kInline);
    for (std::uint32_t i = 0; i < k; ++i) f(x.ids[i]);
    if (n > kInline)
      for (EntityId id : overflow_[c]) f(id);
  }

  void push(std::size_t c, EntityId id) {
    Cell& x = cells_[c];
    if (x.n < kInline)
      x.ids[x.n] = id;
    else
      overflow_[c].push_back(id);
    ++x.n;
  }

  // The first `id` of cell c takes the last id; absent, nothing changes.
  void erase(std::size_t c, EntityId id) {
    Cell& x = cells_[c];
    for (std::uint32_t p = 0; p < x.n; ++p) {
      if (at(c, p) != id) continue;
      at(c, p) = at(c, x.n - 1);
      if (x.n > kInline) overflow_[c].pop_back();
      --x.n;
      return;
    }
  }

  std::vector<EntityId> list(std::size_t c) const {
    std::vector<EntityId> out;
    out.reserve(cells_[c].n);
    each(c, [&](EntityId id) { out.push_back(id); });
    return out;
  }

  void assign(std::size_t c, const std::vector<EntityId>& ids) {
    cells_[c].n = 0;
    overflow_[c].clear();
    for (EntityId id : ids) push(c, id);
  }

 private:
  static constexpr std::uint32_t kInline = 3;
  struct Cell {
    std::uint32_t n = 0;
    EntityId ids[kInline] = {};
  };
  EntityId& at(std::size_t c, std::uint32_t i) { return i < kInline ? cells_[c].ids[i] : overflow_[c][i - kInline]; }
  std::vector<Cell> cells_;
  std::vector<std::vector<EntityId>> overflow_;  // by cell; ids past the first kInline
};

}  // namespace ves::core
