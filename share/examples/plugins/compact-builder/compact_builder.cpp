// A whole Communicating Blocks builder on one page, from SDK parts: VFF for
// travel, the SDK's PerimeterFollower at the structure, and only its agent's
// devices (sensors in, drive and gripper out). Unlike the built-in builder it
// never slows near the site and has no escape for jams; compare frame counts.
#include <ves/construction/perimeter_follower.h>
#include <ves/plugin/register.h>

namespace ves::plugins::example {
namespace vc = ves::construction;

class CompactBuilder final : public plugin::Controller {
 public:
  explicit CompactBuilder(const plugin::Params& p)
      : speed_(p.real("speed")), patience_(static_cast<std::uint64_t>(p.integer("patience"))),
        follower_({p.real("follow-speed"), 0.12, 0.25, 45}) {}

  void bind(plugin::ControlContext& ctx) override {
    const plugin::Agent& a = ctx.agent;
    const char* me = "compact-builder";
    if (!a.avoidance()) throw std::runtime_error("needs an <avoidance>");
    blocks_ = &a.requireSensor<plugin::DetectorSensor>("block", me), structure_ = &a.requireSensor<plugin::DetectorSensor>("site", me);
    hold_ = &a.requireSensor<plugin::BinarySensor>("hold", me), perimeter_ = &a.requireSensor<plugin::RaySetSensor>("perimeter", me);
    position_ = &a.requireSensor<plugin::PositioningSensor>("position", me), link_ = &a.requireSensor<vc::BlockLink>("link", me);
    drive_ = &a.requireActuator<plugin::HolonomicActuator>("drive", me), gripper_ = &a.requireActuator<vc::Gripper>("gripper", me);
  }

  void control(plugin::ControlContext& ctx) override {
    plugin::Agent& a = ctx.agent;
    const core::Vec2 me = position_->position();
    const std::uint64_t now = ctx.frame;
    if (!hold_->active()) {
      building_ = false;
      a.mode = "fetch";
      auto b = blocks_->detection();
      if (b && b->entity != target_) target_ = b->entity, since_ = now;
      if (b && now - since_ > patience_) blocks_->forget(patience_), b.reset();  // out of reach: try another
      if (b) {
        for (const plugin::RayReading& r : perimeter_->rays())
          if (r.hit.entity == b->entity) gripper_->pickUp(b->entity);
        if (b->distance < 2.5) return move((b->position - me).normalized() * speed_);
      }
      return travel(ctx, me, b, 1.0);
    }
    auto s = structure_->detection();
    if (!building_ && s && s->distance < 1.7) building_ = true, follower_.start(s->entity);
    if (building_) {
      a.mode = "build";
      auto step = follower_.step(*link_, *gripper_, me, ctx.timestep, perimeter_->rays());
      if (step.outcome == vc::PerimeterFollower::Outcome::following) return move(step.velocity);
      building_ = false;
    }
    a.mode = "carry";
    travel(ctx, me, s, s ? 1 + 8 / (s->distance * s->distance) : 1.0);  // the thesis's site attraction
  }

 private:
  void travel(plugin::ControlContext& ctx, core::Vec2 me, const std::optional<plugin::Detection>& to, double pull) {
    plugin::SteerRequest q;
    q.origin = me;
    q.heading = heading_;
    q.attraction = pull;
    if (to) q.target = to->position, q.targetEntity = to->entity;
    q.velocity = position_->velocity();
    heading_ = ctx.agent.avoidance()->steer(ctx.agent, q);
    move(heading_ * speed_);
  }
  // World-frame velocity to the drive, which takes the body's.
  void move(core::Vec2 v) { drive_->setVelocity(position_->toBody(v)); }

  double speed_;
  std::uint64_t patience_, since_ = 0;
  vc::PerimeterFollower follower_;
  const plugin::PositioningSensor* position_ = nullptr;
  vc::BlockLink* link_ = nullptr;
  plugin::HolonomicActuator* drive_ = nullptr;
  vc::Gripper* gripper_ = nullptr;  // devices the construction world gives every agent
  plugin::DetectorSensor *blocks_ = nullptr, *structure_ = nullptr;
  const plugin::BinarySensor* hold_ = nullptr;
  const plugin::RaySetSensor* perimeter_ = nullptr;
  core::EntityId target_ = core::kNoEntity;
  core::Vec2 heading_{1, 0};
  bool building_ = false;
};

VES_PLUGIN(controller, CompactBuilder, "compact-builder", "A one-page Communicating Blocks builder from SDK parts.",
           ves::param::real("speed", 4, "ft/s", "travel speed", 0.0),
           ves::param::real("follow-speed", 2, "ft/s", "speed along the structure", 0.0),
           ves::param::integer("patience", 1800, "frames to reach a block before trying another", 1))

}  // namespace ves::plugins::example
