// Positioning (ARGoS's positioning sensor): the agent's own pose in the world
// frame, as a motion-capture system or GPS would give it, with Gaussian noise
// on position and heading if asked for. The velocity is what the last physics
// step left (an odometer's), without noise.
#include <cmath>
#include <numbers>

#include "ves/plugin/agent.h"
#include "ves/plugin/plugin_state.h"
#include "ves/plugin/reading_noise.h"
#include "ves/plugin/register.h"

namespace ves::plugins::sensors {

class Positioning final : public plugin::PositioningSensor {
 public:
  explicit Positioning(const plugin::Params& p)
      : noise_(p.real("noise")), headingNoise_(p.real("heading-noise") * std::numbers::pi / 180) {}

  void bind(const plugin::BindContext& ctx) override {
    noise_.bind(ctx);
    headingNoise_.bind(ctx, "heading");
    world_ = &ctx.world;
    body_ = ctx.agent.body();
    const core::WorldConfig& c = ctx.world.config();
    area_ = {c.minX, c.minY, c.maxX, c.maxY};
    // Readable from the controller's bind(): the starting pose, without noise.
    const core::Footprint& b = ctx.world.entities()[body_].box;
    position_ = {b.x, b.y};
    heading_ = b.yaw;
    facing_ = {b.cosYaw, b.sinYaw};
  }

  void sense(const plugin::SenseContext& ctx) override {
    const core::Footprint& b = ctx.world.entities()[body_].box;
    position_ = {b.x, b.y};
    heading_ = b.yaw;
    facing_ = {b.cosYaw, b.sinYaw};
    if (noise_.on()) position_ += core::Vec2{noise_.draw(ctx.world), noise_.draw(ctx.world)};
    if (headingNoise_.on()) {
      heading_ += headingNoise_.draw(ctx.world);
      facing_ = core::fromAngle(heading_);
    }
  }

  // Without noise nothing is kept per frame: the pose is read when asked
  // (physics does not run between the sense and control phases), so 10,000
  // agents' positioning costs nothing in the sense phase.
  bool senses() const override { return noise_.on() || headingNoise_.on(); }
  core::Vec2 position() const override {
    if (senses()) return position_;
    const core::Footprint& b = world_->entities()[body_].box;
    return {b.x, b.y};
  }
  double heading() const override { return senses() ? heading_ : world_->entities()[body_].box.yaw; }
  core::Vec2 facing() const override {
    if (senses()) return facing_;
    const core::Footprint& b = world_->entities()[body_].box;
    return {b.cosYaw, b.sinYaw};
  }
  // Read when asked: physics does not run between the sense and control phases.
  core::Vec2 velocity() const override { return world_->velocity(body_); }
  Area area() const override { return area_; }

  bool savesState() const override { return true; }
  void saveState(plugin::PluginState& s) const override {
    s.put("position", position_);
    s.put("heading", heading_);
    s.put("facing", facing_);
    noise_.saveState(s);
    headingNoise_.saveState(s);
  }
  void loadState(const plugin::PluginState& s) override {
    position_ = s.vec2("position");
    heading_ = s.real("heading");
    facing_ = s.vec2("facing");
    noise_.loadState(s);
    headingNoise_.loadState(s);
  }

 private:
  plugin::ReadingNoise noise_, headingNoise_;
  const core::World* world_ = nullptr;
  core::EntityId body_ = core::kNoEntity;
  Area area_;
  core::Vec2 position_, facing_{1, 0};
  double heading_ = 0;
};

VES_PLUGIN(sensor, Positioning, "positioning",
           "The agent's own position, heading and velocity in the world frame (ARGoS's positioning sensor).",
           ves::param::real("noise", 0, "world units", "standard deviation of Gaussian noise on each coordinate (0: none)", 0.0),
           ves::param::real("heading-noise", 0, "deg", "standard deviation of Gaussian noise on the heading (0: none)", 0.0))

}  // namespace ves::plugins::sensors
