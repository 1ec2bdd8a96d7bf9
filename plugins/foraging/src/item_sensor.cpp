// Whether the robot carries a food item: in ARGoS the loop functions write it
// into the controller's food data; here the world answers through a sensor,
// so the controller still sees only its devices.
#include "site_of.h"
#include "ves/plugin/agent.h"
#include "ves/plugin/register.h"

namespace ves::plugins::foraging {

class FoodItemSensor final : public plugin::BinarySensor {
 public:
  explicit FoodItemSensor(const plugin::Params&) {}
  void bind(const plugin::BindContext& ctx) override {
    site_ = &siteOf(ctx);
    robot_ = ctx.agent.index();
  }
  void sense(const plugin::SenseContext&) override {}
  bool senses() const override { return false; }  // answers when asked
  bool active() const override { return site_->carrying(robot_); }
  bool savesState() const override { return true; }  // the world keeps what is carried

 private:
  Site* site_ = nullptr;
  int robot_ = 0;
};

VES_PLUGIN(sensor, FoodItemSensor, "food-item", "The foraging world's answer to 'do I carry a food item?' (ARGoS: the loop functions' food data).")

}  // namespace ves::plugins::foraging
