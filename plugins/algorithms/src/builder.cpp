// The builder of thesis Figures 13-14. Empty-handed it finds a free block and
// picks it up; holding one it finds the structure, docks, and follows the
// perimeter counter-clockwise (structure on its left), asking each attached
// block it lines up with whether the face it is beside may take a block.
// Outside build mode VFF/WFM steers it around obstacles.
#include <cmath>
#include <numbers>

#include "ves/construction/devices.h"
#include "ves/construction/perimeter_follower.h"
#include "ves/plugin/plugin_state.h"
#include "ves/plugin/register.h"

namespace ves::plugins::algorithms {
namespace vc = ves::construction;
using core::EntityId;
using core::kNoEntity;
using core::Vec2;

class Builder final : public plugin::Controller {
 public:
  explicit Builder(const plugin::Params& p)
      : speed_(p.real("speed")), slowSpeed_(p.real("slow-speed")),
        slowRadius_(p.real("slow-radius")), slowAtBlocks_(p.text("slow-zone") == "site-and-blocks"), closeBlock_(p.real("close-block")), closeSite_(p.real("close-site")),
        siteGain_(p.real("site-gain")),
        follower_({p.real("follow-speed"), p.real("overshoot"), p.real("align-tolerance"), static_cast<int>(p.integer("lost-frames"))}),
        cooldownFrames_(static_cast<int>(p.integer("cooldown-frames"))),
        giveUpFrames_(static_cast<int>(p.integer("give-up-frames"))),
        stallFrames_(static_cast<int>(p.integer("stall-frames"))),
        trapFrames_(static_cast<int>(p.integer("trap-frames"))),
        trapRadius_(p.real("trap-radius")),
        searchFrames_(static_cast<int>(p.integer("search-frames"))),
        dockTries_(static_cast<int>(p.integer("dock-tries"))),
        labels_{p.text("block-sensor"), p.text("site-sensor"), p.text("hold-sensor"), p.text("perimeter-sensor"),
                p.text("position-sensor"), p.text("link-sensor"), p.text("drive"), p.text("gripper")} {}

  void bind(plugin::ControlContext& ctx) override {
    const plugin::Agent& a = ctx.agent;
    const char* who = "controller 'builder'";
    blocks_ = &a.requireSensor<plugin::DetectorSensor>(labels_[0], who);
    sites_ = &a.requireSensor<plugin::DetectorSensor>(labels_[1], who);
    hold_ = &a.requireSensor<plugin::BinarySensor>(labels_[2], who);
    perimeter_ = &a.requireSensor<plugin::RaySetSensor>(labels_[3], who);
    position_ = &a.requireSensor<plugin::PositioningSensor>(labels_[4], who);
    link_ = &a.requireSensor<vc::BlockLink>(labels_[5], who);
    drive_ = &a.requireActuator<plugin::HolonomicActuator>(labels_[6], who);
    gripper_ = &a.requireActuator<vc::Gripper>(labels_[7], who);
    if (!a.avoidance()) throw std::runtime_error("needs an <avoidance> plugin");
    core::Rng rng = ctx.seeds.stream("builder.heading", static_cast<std::uint64_t>(a.index()));
    heading_ = core::fromAngle(rng.uniform(0, 2 * std::numbers::pi));
    escapeRng_ = ctx.seeds.stream("builder.escape", static_cast<std::uint64_t>(a.index()));
    wanderRng_ = ctx.seeds.stream("builder.wander", static_cast<std::uint64_t>(a.index()));
    stallCheck_ = trapCentre_ = position_->position();
  }

  void control(plugin::ControlContext& ctx) override {
    plugin::Agent& a = ctx.agent;
    const Vec2 pos = position_->position();
    if (cooldown_ > 0) --cooldown_;
    if (escaping(ctx, pos)) return;
    if (!hold_->active()) {
      building_ = false;
      noHeadway(std::nullopt, ctx.frame);
      docks_ = 0;
      auto det = blocks_->detection();
      // No target sticks for ever: one not reached in time is passed over.
      if (det && det->entity != fetching_) fetching_ = det->entity, fetchSince_ = ctx.frame;
      if (det && ctx.frame - fetchSince_ > static_cast<std::uint64_t>(giveUpFrames_)) {
        blocks_->forget(static_cast<std::uint64_t>(giveUpFrames_));
        fetching_ = kNoEntity;
        det.reset();
      }
      a.mode = det ? "fetch" : "search";
      if (det || !searching_) searchSince_ = ctx.frame, wander_.reset();
      searching_ = !det;
      if (!det && wanders(ctx, pos)) return;
      if (det && det->distance <= closeBlock_ && touching(det->entity)) gripper_->pickUp(det->entity);
      if (slowAtBlocks_ && det && det->distance <= slowRadius_) {
        // Final approach: straight at the block. Obstacles beside it (the
        // structure, a wall) would otherwise hold the agent off.
        heading_ = (det->position - pos).normalized();
        move(heading_ * slowSpeed_);
        return;
      }
      navigate(ctx, pos, det, 1.0, speed_);
      return;
    }
    searching_ = false;
    auto det = sites_->detection();
    // Docking at the same block again and again without an attach (free
    // blocks lying against the structure can cut every tour from there short):
    // try another part of the structure.
    if (!building_ && det && dockTries_ > 0 && docks_ >= dockTries_) {
      sites_->forget(static_cast<std::uint64_t>(giveUpFrames_));
      docks_ = 0;
      det.reset();
    }
    if (!building_ && det && det->distance <= closeSite_ && cooldown_ == 0) startBuilding(*det);
    if (building_) {
      noHeadway(std::nullopt, ctx.frame);
      a.mode = "build";
      build(ctx, pos);
      return;
    }
    a.mode = "carry";
    if (noHeadway(det, ctx.frame)) return startEscape(ctx.frame, pos);
    double gain = det ? 1.0 + siteGain_ / std::max(det->distance * det->distance, 1e-6) : 1.0;
    navigate(ctx, pos, det, gain, det && det->distance <= slowRadius_ ? slowSpeed_ : speed_);
  }

  bool savesState() const override { return true; }
  void saveState(plugin::PluginState& s) const override {
    follower_.saveState(s);
    s.put("escape", escape_);
    s.put("escape-heading", escapeHeading_);
    s.put("stall-check", stallCheck_);
    s.put("trap-centre", trapCentre_);
    s.put("trap-since", trapSince_);
    s.put("escape-rng", escapeRng_);
    s.put("wander-rng", wanderRng_);
    s.put("searching", searching_);
    s.put("search-since", searchSince_);
    s.put("wander-since", wanderSince_);
    if (wander_) s.put("wander", *wander_);
    s.put("closest", closest_);
    s.put("docks", docks_);
    s.put("closest-since", closestSince_);
    s.put("fetching", static_cast<std::uint64_t>(fetching_));
    s.put("fetch-since", fetchSince_);
    s.put("heading", heading_);
    s.put("building", building_);
    s.put("cooldown", cooldown_);
  }
  void loadState(const plugin::PluginState& s) override {
    follower_.loadState(s);
    escape_ = static_cast<int>(s.integer("escape"));
    escapeHeading_ = s.vec2("escape-heading");
    stallCheck_ = s.vec2("stall-check");
    trapCentre_ = s.vec2("trap-centre");
    trapSince_ = s.natural("trap-since");
    s.rng("escape-rng", escapeRng_);
    s.rng("wander-rng", wanderRng_);
    searching_ = s.boolean("searching");
    searchSince_ = s.natural("search-since");
    wanderSince_ = s.natural("wander-since");
    wander_.reset();
    if (s.has("wander")) wander_ = s.vec2("wander");
    closest_ = s.real("closest");
    docks_ = static_cast<int>(s.integer("docks"));
    closestSince_ = s.natural("closest-since");
    fetching_ = s.entity("fetching");
    fetchSince_ = s.natural("fetch-since");
    heading_ = s.vec2("heading");
    building_ = s.boolean("building");
    cooldown_ = static_cast<int>(s.integer("cooldown"));
  }

 private:
  void navigate(plugin::ControlContext& ctx, Vec2 pos, const std::optional<plugin::Detection>& det, double attraction,
                double speed) {
    plugin::SteerRequest q;
    q.origin = pos;
    q.heading = heading_;
    q.attraction = attraction;
    if (det) {
      q.target = det->position;
      q.targetEntity = det->entity;
    }
    steer(ctx, q, speed);
  }

  // Where avoidance says to go at `speed`, given the agent's actual motion.
  void steer(plugin::ControlContext& ctx, plugin::SteerRequest& q, double speed) {
    q.velocity = position_->velocity();
    heading_ = ctx.agent.avoidance()->steer(ctx.agent, q);
    move(heading_ * speed);
  }

  // The builder thinks in the world frame; its drive takes the body's.
  void move(Vec2 worldVelocity) { drive_->setVelocity(position_->toBody(worldVelocity)); }

  // A short-sighted searcher can circle the structure for ever: walls and
  // structure balance on a closed orbit that never comes within sensor range
  // of the blocks left. One that has seen no block for search-frames heads for
  // a random point of the arena, and again from there, until it sees one.
  bool wanders(plugin::ControlContext& ctx, Vec2 pos) {
    if (searchFrames_ == 0) return false;
    const std::uint64_t f = ctx.frame;
    if (!wander_ && f - searchSince_ < static_cast<std::uint64_t>(searchFrames_)) return false;
    if (!wander_ || (*wander_ - pos).length() < 1.5 || f - wanderSince_ > static_cast<std::uint64_t>(searchFrames_)) {
      const plugin::PositioningSensor::Area c = position_->area();
      const double m = 2.0;  // keep off the walls
      wander_ = Vec2{wanderRng_.uniform(c.minX + m, c.maxX - m), wanderRng_.uniform(c.minY + m, c.maxY - m)};
      wanderSince_ = f;
    }
    ctx.agent.mode = "wander";
    plugin::SteerRequest q;
    q.origin = pos;
    q.heading = heading_;
    q.target = *wander_;
    steer(ctx, q, speed_);
    return true;
  }

  // Agents can jam one another (three loaded agents in one notch, each an
  // obstacle to the others). One that has hardly moved for stall-frames
  // leaves build mode and wanders off in a random direction for a while.
  // So does one that, in any mode, has not left a circle of trap-radius for
  // trap-frames: VFF can hold an agent jittering in a local minimum (the site
  // beyond a cluster of free blocks) where it never stalls.
  bool escaping(plugin::ControlContext& ctx, Vec2 pos) {
    const std::uint64_t f = ctx.frame;
    if (escape_ > 0) {
      --escape_;
      ctx.agent.mode = "escape";
      plugin::SteerRequest q;
      q.origin = pos;
      q.heading = escapeHeading_;
      // A point far along the escape heading: avoidance that, with no
      // target, keeps the agent's actual course (vff mode 2008) still turns.
      q.target = pos + escapeHeading_ * 1000.0;
      steer(ctx, q, speed_);
      return true;
    }
    if ((pos - trapCentre_).length() > trapRadius_) trapCentre_ = pos, trapSince_ = f;
    const bool trapped = trapFrames_ > 0 && f - trapSince_ >= static_cast<std::uint64_t>(trapFrames_);
    bool stalled = false;
    if (f % static_cast<std::uint64_t>(stallFrames_) == 0) {
      stalled = f > 0 && (pos - stallCheck_).length() < 0.2;
      stallCheck_ = pos;
    }
    if (!stalled && !trapped) return false;
    startEscape(f, pos);
    return false;
  }

  void startEscape(std::uint64_t f, Vec2 pos) {
    trapCentre_ = pos;
    trapSince_ = f;
    stopBuilding(0);
    escape_ = stallFrames_ / 2;
    escapeHeading_ = core::fromAngle(escapeRng_.uniform(0, 2 * std::numbers::pi));
  }

  // Carrying, VFF can also swing an agent to and fro on a line toward the
  // site, wider than trap-radius, never closer than a few feet: one that has
  // not got 0.5 ft nearer to the site for trap-frames backs off too.
  bool noHeadway(const std::optional<plugin::Detection>& det, std::uint64_t f) {
    if (trapFrames_ == 0 || !det) {
      closest_ = 1e18, closestSince_ = f;
      return false;
    }
    if (det->distance < closest_ - 0.5) closest_ = det->distance, closestSince_ = f;
    if (f - closestSince_ < static_cast<std::uint64_t>(trapFrames_)) return false;
    closest_ = 1e18, closestSince_ = f;
    return true;
  }

  bool touching(EntityId e) const {
    for (const plugin::RayReading& r : perimeter_->rays())
      if (r.hit.entity == e) return true;
    return false;
  }

  void startBuilding(const plugin::Detection& target) {
    building_ = true;
    ++docks_;
    follower_.start(target.entity);
  }

  void stopBuilding(int cooldown) {
    building_ = false;
    cooldown_ = cooldown;
  }

  void build(plugin::ControlContext& ctx, Vec2 pos) {
    using Outcome = vc::PerimeterFollower::Outcome;
    const vc::PerimeterFollower::Step s = follower_.step(*link_, *gripper_, pos, ctx.timestep, perimeter_->rays());
    switch (s.outcome) {
      case Outcome::following:
        move(s.velocity);
        if (s.steering) heading_ = s.velocity.normalized();
        return;
      case Outcome::obstacle:  // avoid it first, come back later
        stopBuilding(cooldownFrames_);
        navigate(ctx, pos, std::nullopt, 1.0, speed_);
        return;
      case Outcome::lost: return stopBuilding(0);
      case Outcome::gaveUp: return stopBuilding(cooldownFrames_);
    }
  }

  double speed_, slowSpeed_, slowRadius_;
  bool slowAtBlocks_;  // slow-zone: also on the final approach to a free block (straight at it)
  double closeBlock_, closeSite_, siteGain_;
  vc::PerimeterFollower follower_;
  int cooldownFrames_, giveUpFrames_, stallFrames_;
  int escape_ = 0;
  Vec2 escapeHeading_{1, 0}, stallCheck_, trapCentre_;
  int trapFrames_;
  double trapRadius_;
  std::uint64_t trapSince_ = 0;
  core::Rng escapeRng_{0}, wanderRng_{0};
  int searchFrames_;
  bool searching_ = false;
  std::uint64_t searchSince_ = 0, wanderSince_ = 0;
  std::optional<Vec2> wander_;
  double closest_ = 1e18;
  int dockTries_, docks_ = 0;
  std::uint64_t closestSince_ = 0;
  EntityId fetching_ = kNoEntity;
  std::uint64_t fetchSince_ = 0;
  std::string labels_[8];
  const plugin::PositioningSensor* position_ = nullptr;
  vc::BlockLink* link_ = nullptr;
  plugin::HolonomicActuator* drive_ = nullptr;
  vc::Gripper* gripper_ = nullptr;
  plugin::DetectorSensor* blocks_ = nullptr;
  plugin::DetectorSensor* sites_ = nullptr;
  const plugin::BinarySensor* hold_ = nullptr;
  const plugin::RaySetSensor* perimeter_ = nullptr;
  Vec2 heading_{1, 0};
  bool building_ = false;
  int cooldown_ = 0;
};

VES_PLUGIN(controller, Builder, "builder",
           "Communicating Blocks builder (thesis Fig. 13-14): fetch a block, find the site, follow the perimeter, attach; "
           "with escapes the 2008 builder lacked (stall, trap, headway, dock-tries, wander; share/doc/fidelity.md).",
           ves::param::real("speed", 4.0, "ft/s", "travel speed", 0.0),
           ves::param::real("follow-speed", 2.0, "ft/s", "speed while following the perimeter", 0.0),
           ves::param::real("slow-speed", 1.0, "ft/s", "speed when holding a block near the site", 0.0),
           ves::param::real("slow-radius", 3.0, "ft", "distance to the site below which slow-speed applies", 0.0),
           ves::param::text("slow-zone", "site-and-blocks",
                            "where slow-speed applies: site-and-blocks (carrying near the site, and straight at a free block "
                            "on the final approach) or site (only carrying near the site; blocks approached at full speed, "
                            "as the 2008 builder did with slow-radius 1.614)",
                            {"site-and-blocks", "site"}),
           ves::param::real("close-block", 1.5, "ft", "centre distance at which a touched block can be picked up", 0.0),
           ves::param::real("close-site", 1.614, "ft", "distance to the site at which build mode starts", 0.0),
           ves::param::real("site-gain", 8.0, "ft^2", "extra site attraction: F_ct = 1 + gain/d^2", 0.0),
           ves::param::real("overshoot", 0.12, "ft", "distance travelled past a convex corner before turning", 0.0),
           ves::param::real("align-tolerance", 0.25, "ft", "how far off a block's axis still counts as lined up with it", 0.0, 0.5),
           ves::param::integer("lost-frames", 45, "frames without structure contact before leaving build mode", 1),
           ves::param::integer("cooldown-frames", 30, "frames before build mode may start again after an obstacle", 0),
           ves::param::integer("give-up-frames", 1800, "frames to reach a target block before passing it over", 1),
           ves::param::integer("stall-frames", 240, "frames with hardly any movement after which the agent backs off", 2),
           ves::param::integer("trap-frames", 1200, "frames outside build mode within trap-radius after which the agent backs off (0: never)", 0),
           ves::param::integer("search-frames", 3600, "frames searching without seeing a block after which the agent heads for random points of the arena (0: never)", 0),
           ves::param::integer("dock-tries", 4, "build-mode starts at one site target without an attach after which the site detector looks for another (0: never)", 0),
           ves::param::real("trap-radius", 4.0, "ft", "radius of the circle an agent must leave to count as making headway", 0.0),
           ves::param::text("block-sensor", "block", "label of the free-block detector"),
           ves::param::text("site-sensor", "site", "label of the structure detector"),
           ves::param::text("hold-sensor", "hold", "label of the hold sensor"),
           ves::param::text("perimeter-sensor", "perimeter", "label of the perimeter sensor"),
           ves::param::text("position-sensor", "position", "label of the positioning sensor"),
           ves::param::text("link-sensor", "link", "label of the block link"),
           ves::param::text("drive", "drive", "label of the holonomic drive"),
           ves::param::text("gripper", "gripper", "label of the gripper"))

}  // namespace ves::plugins::algorithms
