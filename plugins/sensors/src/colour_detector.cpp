// A colour detector: one ray sweeping counter-clockwise in small steps, a few
// steps a frame, stopping at the first hit whose object has the wanted colour;
// the next frame goes on from that angle. Once it has a target it stays on it
// while it can see it; a target hidden for longer than hold-frames is dropped
// and the sweep resumes, so no target sticks for ever. With sense-while it
// senses only while (or, with '!', only while not) a binary sensor of the
// same agent is on, as the 2008 builder swept its block detector only
// empty-handed and its site detector only when carrying; in between it keeps
// its angle, and its target unless target-rule is "trip": then, as in the
// 2008 code, a target lives for one trip (sensing that resumes starts a fresh
// sweep from the kept angle) and a nearer object of the colour on the line of
// sight to the target takes over.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "colour.h"
#include "sense_while.h"
#include "ves/plugin/plugin_state.h"
#include "ves/plugin/reading_noise.h"
#include "ves/plugin/agent.h"
#include "ves/plugin/register.h"

namespace ves::plugins::sensors {

class ColourDetector final : public plugin::DetectorSensor {
 public:
  explicit ColourDetector(const plugin::Params& p)
      : colour_(parseColour(p.text("colour"))),
        tolerance_(static_cast<float>(p.real("tolerance"))),
        range_(p.real("range")),
        sweep_(p.real("rate")),
        step_(p.real("step") * std::numbers::pi / 180),
        height_(p.real("height")),
        holdFrames_(p.integer("hold-frames")),
        senseWhile_(p.text("sense-while")),
        noise_(p.real("noise")),
        tripRule_(p.text("target-rule") == "trip") {}

  void bind(const plugin::BindContext& ctx) override {
    senseWhile_.bind(ctx.agent);
    noise_.bind(ctx);
  }

  void sense(const plugin::SenseContext& ctx) override {
    if (!senseWhile_.allows()) {
      paused_ = true;
      return;
    }
    if (tripRule_ && paused_) target_.reset();  // a new trip: a fresh sweep
    paused_ = false;
    const core::World& w = ctx.world;
    const core::Vec2 o = ctx.agent.position(w);
    if (target_) track(w, o, ctx.agent.body());
    if (!target_) sweep(w, o, ctx.agent.body());
    if (target_) {
      const auto& b = w.entities()[target_->entity].box;
      // Noise on what is reported, not on what is tracked: the ray still finds the thing.
      target_->position = {b.x + noise_.draw(w), b.y + noise_.draw(w)};
      target_->distance = (target_->position - o).length();
    }
  }

  std::optional<plugin::Detection> detection() const override { return target_; }
  bool savesState() const override { return true; }
  void saveState(plugin::PluginState& s) const override {
    s.put("angle", angle_);
    if (target_) {
      s.put("target", static_cast<std::uint64_t>(target_->entity));
      s.put("target-position", target_->position);
      s.put("target-distance", target_->distance);
    }
    s.put("last-seen", lastSeen_);
    s.put("ignored", static_cast<std::uint64_t>(ignored_));
    s.put("ignore-until", ignoreUntil_);
    s.put("paused", paused_);
    noise_.saveState(s);
  }
  void loadState(const plugin::PluginState& s) override {
    angle_ = s.real("angle");
    target_.reset();
    if (s.has("target"))
      target_ = plugin::Detection{s.entity("target"), s.vec2("target-position"), s.real("target-distance")};
    if (target_ && target_->entity == core::kNoEntity) target_.reset();
    lastSeen_ = s.natural("last-seen");
    ignored_ = s.entity("ignored");
    ignoreUntil_ = s.natural("ignore-until");
    paused_ = s.has("paused") && s.boolean("paused");
    noise_.loadState(s);
  }
  void forget(std::uint64_t ignoreFrames) override {
    if (target_ && ignoreFrames) {
      ignored_ = target_->entity;
      ignoreUntil_ = lastSeen_ + ignoreFrames;
    }
    target_.reset();
  }

 private:
  // Locked on: one ray at the target each frame keeps the ray pointing at it.
  // Hidden, it is remembered for hold-frames; gone or changed, it is dropped.
  void track(const core::World& w, core::Vec2 o, core::EntityId self) {
    const core::EntityId e = target_->entity;
    if (!matches(w, e) || distanceTo(w, o, e) > range_) {
      target_.reset();
      return;
    }
    const auto& b = w.entities()[e].box;
    const core::Vec2 to = core::Vec2{b.x, b.y} - o;
    core::RayHit hit = w.cast(o, to.normalized(), range_, height_, self);
    if (hit.entity == e) {
      lastSeen_ = w.frame();
      angle_ = std::atan2(to.y, to.x);
    } else if (tripRule_ && hit && matches(w, hit.entity)) {
      // Nearer on the same line of sight: it takes over.
      target_ = plugin::Detection{hit.entity, {}, 0};
      lastSeen_ = w.frame();
      angle_ = std::atan2(to.y, to.x);
    } else if (holdFrames_ >= 0 && w.frame() - lastSeen_ > static_cast<std::uint64_t>(holdFrames_)) {
      target_.reset();
    }
  }

  // Searching: a few steps counter-clockwise a frame; stop at the first match.
  // The frame's rays are cast as one fan (the same hits as one cast each).
  void sweep(const core::World& w, core::Vec2 o, core::EntityId self) {
    int steps = std::max(1, static_cast<int>(std::lround(sweep_ / step_)));
    const int chunk = std::clamp(static_cast<int>(std::numbers::pi / step_) - 1, 1, kFan);
    // Scratch of this thread, not of the sensor: 10,000 agents' detectors stay small.
    thread_local core::RayHit hits_[kFan];
    while (steps > 0) {
      const int n = std::min(steps, chunk);
      w.castFan(o, angle_, step_, n, range_, height_, self, hits_);
      for (int i = 0; i < n; ++i) {
        const core::RayHit& hit = hits_[i];
        if (hit && matches(w, hit.entity) && !(hit.entity == ignored_ && w.frame() < ignoreUntil_)) {
          target_ = plugin::Detection{hit.entity, {}, 0};
          lastSeen_ = w.frame();
          angle_ = std::fmod(angle_ + i * step_, 2 * std::numbers::pi);
          return;  // the next frame goes on from this angle
        }
      }
      angle_ = std::fmod(angle_ + n * step_, 2 * std::numbers::pi);
      steps -= n;
    }
  }
  static constexpr int kFan = 32;

  bool matches(const core::World& w, core::EntityId e) const {
    const core::Entity& en = w.entities()[e];
    return en.colour.near(colour_, tolerance_) && en.inGrid && height_ >= en.box.z0 && height_ <= en.box.z1;
  }
  static double distanceTo(const core::World& w, core::Vec2 o, core::EntityId e) {
    const auto& b = w.entities()[e].box;
    return (core::Vec2{b.x, b.y} - o).length();
  }

  core::Colour colour_;
  float tolerance_;
  double range_, sweep_, step_, height_;
  std::int64_t holdFrames_;
  SenseWhile senseWhile_;
  plugin::ReadingNoise noise_;
  bool tripRule_;
  bool paused_ = false;  // sense-while held it back last frame
  double angle_ = 0;
  std::optional<plugin::Detection> target_;
  std::uint64_t lastSeen_ = 0;
  core::EntityId ignored_ = core::kNoEntity;
  std::uint64_t ignoreUntil_ = 0;
};

VES_PLUGIN(sensor, ColourDetector, "colour-detector",
           "Sweeping ray that reports the first object of a given colour (e.g. free blocks, the structure).",
           ves::param::text("colour", "white", "colour to detect: white, dark-grey, grey, red or r,g,b"),
           ves::param::real("tolerance", 0.05, "", "largest difference per colour component", 0.0, 1.0),
           ves::param::real("range", 70, "ft", "length of the ray", 0.0),
           ves::param::real("rate", 0.2, "rad/frame", "angle swept per frame", 0.0),
           ves::param::real("step", 1.12, "deg", "angle between successive rays of the sweep", 0.01, 360.0),
           ves::param::real("height", 0.5, "ft", "height of the ray above the floor", 0.0),
           ves::param::integer("hold-frames", 300, "frames a hidden target is remembered (-1: until it is gone)", -1),
           ves::param::text("sense-while", "always", "sense only while the binary sensor LABEL is on (LABEL) or off (!LABEL); 'always'"),
           ves::param::real("noise", 0, "ft", "standard deviation of Gaussian noise on each coordinate of the target's reported position (0: none)", 0.0),
           ves::param::text("target-rule", "track",
                            "track (keep the target through pauses; a hidden one for hold-frames) or trip (2008: a target lasts "
                            "one trip, each resumed sweep starts afresh, a nearer object of the colour in the way takes over)",
                            {"track", "trip"}))

}  // namespace ves::plugins::sensors
