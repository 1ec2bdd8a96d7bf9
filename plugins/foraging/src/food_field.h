#pragma once
// The food items on the floor: discs of one radius, found by position through
// a bucket grid (1,000 robots ask four times a frame where they stand), moved
// when one is dropped in the nest, hidden while carried.
#include <functional>
#include <vector>

#include "world_parts.h"
#include "ves/plugin/plugin_state.h"

namespace ves::plugins::foraging {

class FoodField {
 public:
  FoodField(double radius, double arenaWidth, double arenaDepth);
  int add(core::Vec2 at);              // a new item; its index
  void move(int item, core::Vec2 to);  // shown again at `to`
  void hide(int item);                 // carried: not on the floor
  // The first item (lowest index) whose disc covers p (strictly within the
  // radius, as the loop functions test), or -1.
  int itemAt(core::Vec2 p) const;
  int size() const { return static_cast<int>(items_.size()); }
  core::Vec2 position(int item) const { return items_[static_cast<std::size_t>(item)].at; }
  bool shown(int item) const { return items_[static_cast<std::size_t>(item)].shown; }
  void forEachShown(const std::function<void(core::Vec2)>& f) const;

  void saveState(plugin::PluginState& s) const;
  void loadState(const plugin::PluginState& s);

 private:
  struct Item { core::Vec2 at; bool shown = true; };
  std::size_t cellOf(core::Vec2 p) const;
  void insert(int item);
  void erase(int item);
  double radius_, x0_, y0_, cell_;
  int columns_, rows_;
  std::vector<Item> items_;
  std::vector<std::vector<int>> cells_;
};

}  // namespace ves::plugins::foraging
