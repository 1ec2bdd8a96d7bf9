#include "learning_structure.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "ves/plugin/plugin_state.h"

namespace ves::plugins::algorithms {
namespace vc = ves::construction;
using vc::Cell;
using vc::SideState;

void LearningStructure::start(const vc::StructureStart& st) {
  shape_ = st.shape;
  order_ = vc::BuildOrder::fromShape(shape_);
  if (order_.problem()) throw std::runtime_error("the shape cannot be built with this block kind: " + *order_.problem());
  if (!can_.labels) {
    // A robot counts from the seed, so it must be able to reach it however
    // far the structure has grown: a face of the seed must look out of the shape.
    bool outline = false;
    for (vc::Face f : vc::kFaces) outline = outline || !shape_.contains(vc::offset(f));
    if (!outline)
      throw std::runtime_error("inert blocks need the seed on the shape's outline (robots count their way from it, and "
                               "all four of its neighbours are in the shape); move the seed with <shape seed=\"COLUMN,ROW\">");
  }
  misread_ = st.misread;
  const auto cells = static_cast<std::size_t>(shape_.boxCells());
  filled_.assign(cells, 0);
  filled_[static_cast<std::size_t>(shape_.index({0, 0}))] = 1;
  records_.assign(can_.records ? cells : 0, {});
  tours_.assign(static_cast<std::size_t>(st.agents), {});
  for (std::size_t a = 0; a < tours_.size(); ++a) {
    tours_[a].known.assign(cells, 0);
    newTour(tours_[a]);
    tours_[a].misreadRng = st.seeds.stream("faults.misread", a);
  }
}

bool LearningStructure::known(const std::vector<char>& map, Cell c) const {
  const int i = shape_.index(c);
  return i >= 0 && !map.empty() && map[static_cast<std::size_t>(i)];
}

void LearningStructure::newTour(Tour& t) const {
  std::fill(t.known.begin(), t.known.end(), 0);
  t.known[static_cast<std::size_t>(shape_.index({0, 0}))] = 1;  // the seed is there from the start
  t.read.clear();
  t.writes.clear();
  t.located = t.hasPrevious = false;
}

void LearningStructure::attached(Cell cell, std::uint64_t, int agent) {
  const auto i = static_cast<std::size_t>(shape_.index(cell));
  filled_[i] = 1;
  Tour& t = tours_[static_cast<std::size_t>(agent)];
  if (can_.records) {
    // The new block starts with what its robot knew, itself included.
    records_[i] = t.known;
    records_[i][i] = 1;
  }
  newTour(t);  // it leaves to fetch another block
}

void LearningStructure::deliver(std::uint64_t) {
  if (!can_.records) return;
  // Writes asked for in the control phase, in agent order: only facts
  // ("filled") are ever written, so a record never claims an empty cell.
  for (Tour& t : tours_) {
    for (int b : t.writes) {
      std::vector<char>& r = records_[static_cast<std::size_t>(b)];
      if (r.empty()) r.assign(t.known.size(), 0);
      for (std::size_t k = 0; k < r.size(); ++k) r[k] |= t.known[k];
    }
    t.writes.clear();
  }
}

void LearningStructure::touch(int agent, Cell block, std::uint64_t frame) {
  Tour& t = tours_[static_cast<std::size_t>(agent)];
  if (!t.touching || frame > t.last + static_cast<std::uint64_t>(forgetFrames_)) newTour(t);
  t.touching = true;
  t.last = frame;
  for (const auto& [at, taken] : t.read)
    if (at == block) {  // read once a tour
      t.previous = taken;
      return;
    }
  Cell believed = block;
  if (can_.labels) {
    if (misread_ > 0 && t.misreadRng.uniform() < misread_) {
      // A wrong label: any other cell of the shape.
      const auto others = static_cast<std::uint64_t>(shape_.size() - 1);
      if (others > 0) {
        const Cell c = shape_.cells()[static_cast<std::size_t>(t.misreadRng.below(others))];
        believed = c == block ? shape_.cells().back() : c;
      }
    }
    // Blocks touched one after another are at most two cells apart (one
    // on each side of a robot in a notch): a label that does not fit the
    // last block touched means one of them is wrong, and the robot starts
    // learning again.
    if (t.hasPrevious && std::max(std::abs(believed.x - t.previous.x), std::abs(believed.y - t.previous.y)) > 2) newTour(t);
  } else {
    // Inert blocks: only the seed can be told apart. Until it reaches the
    // seed a robot does not know where it is; from there on it counts its
    // way along the structure, which on a lattice of unit blocks is exact.
    if (block == Cell{0, 0}) t.located = true;
    if (!t.located) return;
  }
  t.located = true;
  t.read.emplace_back(block, believed);
  t.previous = believed;
  t.hasPrevious = true;
  if (const int i = shape_.index(believed); i >= 0) t.known[static_cast<std::size_t>(i)] = 1;
  if (can_.records) {
    const auto i = static_cast<std::size_t>(shape_.index(block));
    const std::vector<char>& r = records_[i];
    for (std::size_t k = 0; k < r.size(); ++k) t.known[k] |= r[k];
    t.writes.push_back(static_cast<int>(i));
  }
}

SideState LearningStructure::side(int agent, Cell block, vc::Face face) const {
  const Tour& t = tours_[static_cast<std::size_t>(agent)];
  if (!t.located) return SideState::notAttachable;
  const Cell* believed = nullptr;
  for (const auto& [at, taken] : t.read)
    if (at == block) believed = &taken;
  if (!believed) return SideState::notAttachable;
  const Cell c = *believed + vc::offset(face);
  if (!shape_.contains(c) || known(t.known, c)) return SideState::notAttachable;
  for (Cell n : order_.needs(c))
    if (!known(t.known, n)) return SideState::forbidden;  // not proven yet
  return SideState::attachable;
}

// The data line shows what a robot that knew the whole structure would be told.
SideState LearningStructure::side(Cell block, vc::Face face) const {
  if (!filled(block)) return SideState::notAttachable;
  const Cell c = block + vc::offset(face);
  if (!shape_.contains(c) || filled(c)) return SideState::notAttachable;
  for (Cell n : order_.needs(c))
    if (!filled(n)) return SideState::forbidden;
  return SideState::attachable;
}

namespace {
std::string cells(const std::vector<std::pair<Cell, Cell>>& read) {
  std::string s;
  for (const auto& [a, b] : read)
    s += (s.empty() ? "" : " ") + std::to_string(a.x) + "," + std::to_string(a.y) + ":" + std::to_string(b.x) + "," + std::to_string(b.y);
  return s;
}
}  // namespace

void LearningStructure::saveState(plugin::PluginState& s) const {
  s.putFlags("filled", filled_);
  for (std::size_t i = 0; i < records_.size(); ++i)
    if (!records_[i].empty()) s.putFlags("record" + std::to_string(i), records_[i]);
  for (std::size_t a = 0; a < tours_.size(); ++a) {
    const Tour& t = tours_[a];
    const std::string k = "tour" + std::to_string(a) + ".";
    s.put(k + "last", t.last);
    s.put(k + "touching", t.touching);
    s.put(k + "located", t.located);
    s.putFlags(k + "known", t.known);
    s.put(k + "read", cells(t.read));
    s.put(k + "previous-x", t.previous.x);
    s.put(k + "previous-y", t.previous.y);
    s.put(k + "has-previous", t.hasPrevious);
    std::string w;
    for (int b : t.writes) w += (w.empty() ? "" : " ") + std::to_string(b);
    s.put(k + "writes", w);
    s.put(k + "misread-rng", t.misreadRng);
  }
}

void LearningStructure::loadState(const plugin::PluginState& s) {
  const std::size_t size = filled_.size();
  filled_ = s.flags("filled", size);
  for (std::size_t i = 0; i < records_.size(); ++i) {
    const std::string key = "record" + std::to_string(i);
    records_[i] = s.has(key) ? s.flags(key, size) : std::vector<char>{};
  }
  for (std::size_t a = 0; a < tours_.size(); ++a) {
    Tour& t = tours_[a];
    const std::string k = "tour" + std::to_string(a) + ".";
    t.last = s.natural(k + "last");
    t.touching = s.boolean(k + "touching");
    t.located = s.boolean(k + "located");
    t.known = s.flags(k + "known", size);
    t.read.clear();
    std::string text = s.text(k + "read");
    for (std::size_t at = 0; at < text.size();) {
      std::size_t end = text.find(' ', at);
      if (end == std::string::npos) end = text.size();
      int ax, ay, bx, by;
      if (std::sscanf(text.substr(at, end - at).c_str(), "%d,%d:%d,%d", &ax, &ay, &bx, &by) != 4 || !shape_.contains({ax, ay}))
        throw std::runtime_error("state value '" + k + "read' is malformed");
      t.read.emplace_back(Cell{ax, ay}, Cell{bx, by});
      at = end + 1;
    }
    t.previous = {static_cast<int>(s.integer(k + "previous-x")), static_cast<int>(s.integer(k + "previous-y"))};
    t.hasPrevious = s.boolean(k + "has-previous");
    t.writes.clear();
    std::string w = s.text(k + "writes");
    for (std::size_t at = 0; at < w.size();) {
      std::size_t end = w.find(' ', at);
      if (end == std::string::npos) end = w.size();
      const long b = std::strtol(w.substr(at, end - at).c_str(), nullptr, 10);
      if (b < 0 || static_cast<std::size_t>(b) >= records_.size()) throw std::runtime_error("state value '" + k + "writes' is malformed");
      t.writes.push_back(static_cast<int>(b));
      at = end + 1;
    }
    s.rng(k + "misread-rng", t.misreadRng);
  }
}

}  // namespace ves::plugins::algorithms
