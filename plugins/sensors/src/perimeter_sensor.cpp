// Perimeter: eight short rays, two per face, from just inside the agent's
// corners and pointing straight out. Enough to feel which faces touch
// something and to line up with a block's face. group = face (0 east,
// 1 north, 2 west, 3 south).
#include <algorithm>

#include "ves/plugin/plugin_state.h"
#include "ves/plugin/agent.h"
#include "ves/plugin/register.h"

namespace ves::plugins::sensors {

class PerimeterSensor final : public plugin::RaySetSensor {
 public:
  explicit PerimeterSensor(const plugin::Params& p)
      : length_(p.real("length")), inset_(p.real("inset")), height_(p.real("height")) {
    rays_.resize(8);
  }

  void sense(const plugin::SenseContext& ctx) override {
    const core::World& w = ctx.world;
    const core::Footprint& me = w.entities()[ctx.agent.body()].box;
    const double hx = me.hx, hy = me.hy, ix = hx - inset_, iy = hy - inset_;
    // origin offsets and directions: east, north, west, south; two rays each
    const core::Vec2 off[8] = {{hx, iy}, {hx, -iy}, {ix, hy}, {-ix, hy}, {-hx, iy}, {-hx, -iy}, {ix, -hy}, {-ix, -hy}};
    const core::Vec2 dir[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    // The rays are short: test them against the few boxes near the agent
    // rather than walking the grid eight times.
    near_.clear();
    const double reach = length_ + 1e-3;
    // Boxes out of the rays' height (the block the agent carries) are left out at once.
    w.grid().forEachInBox(me.x - hx - reach, me.y - hy - reach, me.x + hx + reach, me.y + hy + reach, [&](core::EntityId id) {
      const core::Footprint& b = w.entities()[id].box;
      if (id == ctx.agent.body() || height_ < b.z0 || height_ > b.z1) return;
      if (std::find(near_.begin(), near_.end(), id) == near_.end()) near_.push_back(id);
    });
    for (int i = 0; i < 8; ++i) {
      plugin::RayReading& r = rays_[static_cast<std::size_t>(i)];
      r.group = i / 2;
      r.direction = dir[i / 2];
      r.origin = core::Vec2{me.x, me.y} + off[i];
      r.range = length_;
      r.hit = core::RayHit{};
      // Start a hair inside the agent so a face already in contact counts.
      const core::Vec2 start = r.origin - r.direction * 1e-3;
      double best = reach;
      for (core::EntityId id : near_) {
        double t = core::rayBoxDistance(w.entities()[id].box, start, r.direction, best, height_);
        if (t >= 0 && (t < best || (t == best && id < r.hit.entity))) {
          best = t;
          r.hit.entity = id;
        }
      }
      if (r.hit) {
        r.hit.distance = std::max(0.0, best - 1e-3);
        r.hit.point = start + r.direction * best;
      }
    }
  }

  std::span<const plugin::RayReading> rays() const override { return rays_; }
  bool savesState() const override { return true; }
  void saveState(plugin::PluginState& s) const override {
    plugin::saveRays(s, rays_);
    s.put("near", plugin::idList(near_));
  }
  void loadState(const plugin::PluginState& s) override {
    plugin::loadRays(s, rays_);
    near_ = plugin::entityList(s, "near");
  }

 private:
  double length_, inset_, height_;
  std::vector<plugin::RayReading> rays_;
  std::vector<core::EntityId> near_;
};

VES_PLUGIN(sensor, PerimeterSensor, "perimeter", "Eight short rays, two per face, pointing out from the agent's corners.",
           ves::param::real("length", 0.2, "ft", "length of each ray", 0.0),
           ves::param::real("inset", 0.05, "ft", "how far inside the corner each ray starts along its face", 0.0, 0.5),
           ves::param::real("height", 0.5, "ft", "height of the rays above the floor", 0.0))

}  // namespace ves::plugins::sensors
