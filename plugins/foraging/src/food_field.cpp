#include "food_field.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ves::plugins::foraging {

FoodField::FoodField(double radius, double arenaWidth, double arenaDepth)
    : radius_(radius), x0_(-arenaWidth / 2), y0_(-arenaDepth / 2), cell_(std::max(2 * radius, 0.05)) {
  columns_ = static_cast<int>(std::ceil(arenaWidth / cell_)) + 1;
  rows_ = static_cast<int>(std::ceil(arenaDepth / cell_)) + 1;
  cells_.resize(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_));
}

std::size_t FoodField::cellOf(core::Vec2 p) const {
  const int cx = std::clamp(static_cast<int>((p.x - x0_) / cell_), 0, columns_ - 1);
  const int cy = std::clamp(static_cast<int>((p.y - y0_) / cell_), 0, rows_ - 1);
  return static_cast<std::size_t>(cy) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(cx);
}

void FoodField::insert(int item) {
  auto& c = cells_[cellOf(items_[static_cast<std::size_t>(item)].at)];
  c.insert(std::lower_bound(c.begin(), c.end(), item), item);
}
void FoodField::erase(int item) {
  auto& c = cells_[cellOf(items_[static_cast<std::size_t>(item)].at)];
  c.erase(std::find(c.begin(), c.end(), item));
}

int FoodField::add(core::Vec2 at) {
  items_.push_back({at, true});
  insert(size() - 1);
  return size() - 1;
}

void FoodField::move(int item, core::Vec2 to) {
  Item& it = items_[static_cast<std::size_t>(item)];
  if (it.shown) erase(item);
  it.at = to;
  it.shown = true;
  insert(item);
}

void FoodField::hide(int item) {
  Item& it = items_[static_cast<std::size_t>(item)];
  if (!it.shown) return;
  erase(item);
  it.shown = false;
}

int FoodField::itemAt(core::Vec2 p) const {
  // A disc covering p has its centre within one cell of p's.
  const int cx = static_cast<int>((p.x - x0_) / cell_), cy = static_cast<int>((p.y - y0_) / cell_);
  int best = -1;
  for (int y = std::max(0, cy - 1); y <= std::min(rows_ - 1, cy + 1); ++y)
    for (int x = std::max(0, cx - 1); x <= std::min(columns_ - 1, cx + 1); ++x)
      for (int i : cells_[static_cast<std::size_t>(y) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(x)])
        if ((best < 0 || i < best) && (items_[static_cast<std::size_t>(i)].at - p).lengthSquared() < radius_ * radius_) best = i;
  return best;
}

void FoodField::forEachShown(const std::function<void(core::Vec2)>& f) const {
  for (const Item& i : items_)
    if (i.shown) f(i.at);
}

void FoodField::saveState(plugin::PluginState& s) const {
  s.put("items", static_cast<std::int64_t>(items_.size()));
  for (std::size_t i = 0; i < items_.size(); ++i) {
    s.put("item" + std::to_string(i), items_[i].at);
    s.put("shown" + std::to_string(i), items_[i].shown);
  }
}

void FoodField::loadState(const plugin::PluginState& s) {
  if (s.integer("items") != size()) throw std::runtime_error("the checkpoint has another number of food items");
  for (auto& c : cells_) c.clear();
  for (std::size_t i = 0; i < items_.size(); ++i) {
    items_[i].at = s.vec2("item" + std::to_string(i));
    items_[i].shown = s.boolean("shown" + std::to_string(i));
    if (items_[i].shown) insert(static_cast<int>(i));
  }
}

}  // namespace ves::plugins::foraging
