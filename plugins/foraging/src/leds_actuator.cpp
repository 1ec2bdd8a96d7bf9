// ARGoS's LEDs actuator, all the ring one colour: shown in pictures on top of
// the robot (the foraging controller's red resting, green exploring, blue
// returning).
#include "site_of.h"
#include "ves/foraging/devices.h"
#include "ves/plugin/agent.h"
#include "ves/plugin/register.h"

namespace ves::plugins::foraging {

class RingLeds final : public ves::foraging::LedsActuator {
 public:
  explicit RingLeds(const plugin::Params&) {}
  void bind(const plugin::BindContext& ctx) override {
    site_ = &siteOf(ctx);
    me_ = ctx.agent.index();
  }
  // The colour is the robot's own slot in the world: set at once.
  void setColour(core::Colour c) override { site_->setLed(me_, c); }
  void act(plugin::ActContext&) override {}
  bool acts() const override { return false; }
  bool savesState() const override { return true; }  // the world keeps the colours

 private:
  Site* site_ = nullptr;
  int me_ = 0;
};

VES_PLUGIN(actuator, RingLeds, "leds", "The foot-bot's LED ring, one colour for all (ARGoS leds SetAllColors); drawn on the robot.")

}  // namespace ves::plugins::foraging
