// Shapes with holes (after Fitzsimmons & Flatland, arXiv 1104.3847): blocks
// that share news of every attachment at once, as communicating-blocks does
// at hop latency 0, and answer from an order worked out from the blueprint.
// The order (construction::BuildOrder) fills every row and column outward
// from a root, so no block is ever placed between two placed blocks and the
// separation rule holds; on top of it, a cell may not take a block that would
// shut a hole off from the outside while a shape cell beside that hole is
// still empty (robots could never reach it). The blueprint is checked at the
// start by filling it in many random orders the rule allows: one that gets
// stuck makes the shape refused, naming where.
#include <deque>
#include <stdexcept>

#include "ves/construction/build_order.h"
#include "ves/construction/structure.h"
#include "ves/plugin/plugin_state.h"
#include "ves/plugin/register.h"

namespace ves::plugins::algorithms {
namespace vc = ves::construction;
using vc::Cell;
using vc::SideState;

class OrderedHoles final : public vc::Structure {
 public:
  explicit OrderedHoles(const plugin::Params& p) : checks_(static_cast<int>(p.integer("order-checks"))) {}

  bool acceptsHoles() const override { return true; }

  void start(const vc::StructureStart& st) override {
    shape_ = st.shape;
    order_ = vc::BuildOrder::fromShape(shape_);
    if (order_.problem()) throw std::runtime_error("no order fills this shape: " + *order_.problem());
    findHoles();
    filled_.assign(static_cast<std::size_t>(shape_.boxCells()), 0);
    filled_[index({0, 0})] = 1;
    core::Rng rng = st.seeds.stream("ordered-holes.check");
    for (int k = 0; k < checks_; ++k) checkRandomFill(rng);
  }
  void attached(Cell cell, std::uint64_t, int) override { filled_[index(cell)] = 1; }
  void deliver(std::uint64_t) override {}
  SideState side(Cell block, vc::Face face) const override {
    if (!isFilled(filled_, block)) return SideState::notAttachable;
    const Cell c = block + vc::offset(face);
    if (!shape_.contains(c) || isFilled(filled_, c)) return SideState::notAttachable;
    return allowed(filled_, c) ? SideState::attachable : SideState::forbidden;
  }

  bool savesState() const override { return true; }
  void saveState(plugin::PluginState& s) const override { s.putFlags("filled", filled_); }
  void loadState(const plugin::PluginState& s) override { filled_ = s.flags("filled", filled_.size()); }

 private:
  struct Hole {
    std::vector<Cell> cells, beside;  // the hole's empty cells; the shape cells next to them
  };

  std::size_t index(Cell c) const { return static_cast<std::size_t>(shape_.index(c)); }
  bool isFilled(const std::vector<char>& f, Cell c) const { return shape_.contains(c) && f[index(c)]; }

  void findHoles() {
    holes_.clear();
    std::vector<Cell> open = shape_.holes();
    std::vector<char> seen(static_cast<std::size_t>(shape_.boxCells()), 0);
    auto isHole = [&](Cell c) { return shape_.index(c) >= 0 && !shape_.contains(c); };
    for (Cell start : open) {
      if (seen[index(start)]) continue;
      Hole h;
      std::deque<Cell> q{start};
      seen[index(start)] = 1;
      while (!q.empty()) {
        const Cell c = q.front();
        q.pop_front();
        h.cells.push_back(c);
        for (vc::Face f : vc::kFaces) {
          const Cell n = c + vc::offset(f);
          if (shape_.contains(n)) {
            bool known = false;
            for (Cell b : h.beside) known = known || b == n;
            if (!known) h.beside.push_back(n);
          } else if (isHole(n) && !seen[index(n)]) {
            seen[index(n)] = 1;
            q.push_back(n);
          }
        }
      }
      holes_.push_back(std::move(h));
    }
  }

  // May `c` take a block, the structure being `f`? Its needs are filled, and
  // no hole is shut off from the outside while a cell beside it is empty.
  bool allowed(const std::vector<char>& f, Cell c) const {
    for (Cell n : order_.needs(c))
      if (!isFilled(f, n)) return false;
    if (holes_.empty()) return true;
    // Flood the empty cells from outside the bounding box, c counted as filled.
    const Cell lo = shape_.min() - Cell{1, 1}, hi = shape_.max() + Cell{1, 1};
    const int w = hi.x - lo.x + 1, h = hi.y - lo.y + 1;
    std::vector<char> out(static_cast<std::size_t>(w * h), 0);
    auto at = [&](Cell p) { return static_cast<std::size_t>((p.y - lo.y) * w + (p.x - lo.x)); };
    auto empty = [&](Cell p) { return !(p == c) && !isFilled(f, p); };
    std::deque<Cell> q{lo};
    out[at(lo)] = 1;
    while (!q.empty()) {
      const Cell p = q.front();
      q.pop_front();
      for (vc::Face d : vc::kFaces) {
        const Cell n = p + vc::offset(d);
        if (n.x < lo.x || n.y < lo.y || n.x > hi.x || n.y > hi.y || out[at(n)] || !empty(n)) continue;
        out[at(n)] = 1;
        q.push_back(n);
      }
    }
    for (const Hole& hole : holes_) {
      if (out[at(hole.cells.front())]) continue;  // still open to the outside
      for (Cell b : hole.beside)
        if (!(b == c) && !isFilled(f, b)) return false;
    }
    return true;
  }

  // Robots attach wherever the rule allows, in no set order: fill the shape
  // in a random such order and make sure it never gets stuck.
  void checkRandomFill(core::Rng& rng) const {
    std::vector<char> f(filled_.size(), 0);
    f[index({0, 0})] = 1;
    for (int placed = 1; placed < shape_.size(); ++placed) {
      std::vector<Cell> ready;
      for (Cell c : shape_.cells()) {
        if (f[index(c)]) continue;
        bool touches = false;
        for (vc::Face d : vc::kFaces) touches = touches || isFilled(f, c + vc::offset(d));
        if (touches && allowed(f, c)) ready.push_back(c);
      }
      if (ready.empty()) {
        Cell stuck{};
        for (Cell c : shape_.cells())
          if (!f[index(c)]) {
            stuck = c;
            break;
          }
        throw std::runtime_error("no safe order fills this shape: a fill allowed by the rule got stuck after " +
                                 std::to_string(placed) + " of " + std::to_string(shape_.size()) + " cells, with " +
                                 vc::cellText(stuck) + " unreachable or waiting");
      }
      f[index(ready[static_cast<std::size_t>(rng.below(ready.size()))])] = 1;
    }
  }

  int checks_;
  vc::Shape shape_;
  vc::BuildOrder order_;
  std::vector<Hole> holes_;
  std::vector<char> filled_;
};

VES_WORLD_PART("structure", OrderedHoles, "ordered-holes",
           "Shapes with holes (after Fitzsimmons & Flatland): blocks that share news at once and answer from an order "
           "worked out from the blueprint, so that no block goes between two placed blocks and no hole is shut while a "
           "cell beside it is empty (share/doc/block-kinds.md).",
           ves::param::integer("order-checks", 50, "random fills of the blueprint tried at the start to show the order never gets stuck", 1, 10000))

}  // namespace ves::plugins::algorithms
