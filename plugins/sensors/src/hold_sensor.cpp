// Hold: one short ray straight up from the agent's centre; anything there
// means the agent is holding a block.
#include "ves/plugin/plugin_state.h"
#include "ves/plugin/agent.h"
#include "ves/plugin/register.h"

namespace ves::plugins::sensors {

class HoldSensor final : public plugin::BinarySensor {
 public:
  explicit HoldSensor(const plugin::Params& p) : length_(p.real("length")) {}

  void sense(const plugin::SenseContext& ctx) override {
    const core::World& w = ctx.world;
    const core::Footprint& me = w.entities()[ctx.agent.body()].box;
    const double z0 = (me.z0 + me.z1) / 2, z1 = z0 + length_;
    active_ = false;
    w.grid().forEachInBox(me.x, me.y, me.x, me.y, [&](core::EntityId id) {
      if (id == ctx.agent.body() || active_) return;
      const core::Footprint& b = w.entities()[id].box;
      if (b.z1 > me.z1 - 1e-9 && b.z0 < z1 && b.contains(me.x, me.y)) active_ = true;
    });
  }

  bool active() const override { return active_; }
  bool savesState() const override { return true; }
  void saveState(plugin::PluginState& s) const override { s.put("active", active_); }
  void loadState(const plugin::PluginState& s) override { active_ = s.boolean("active"); }

 private:
  double length_;
  bool active_ = false;
};

VES_PLUGIN(sensor, HoldSensor, "hold", "Vertical ray up from the agent's centre: is it carrying something?",
           ves::param::real("length", 1.6, "ft", "length of the ray from the agent's centre", 0.0))

}  // namespace ves::plugins::sensors
