// A camera: the agent's own view rendered off-screen (OSMesa) at a small size
// every few frames, and colour blobs found in it: the thing of the wanted
// colour that fills the most pixels becomes the target. Offered as a
// DetectorSensor, so a builder can use it where it uses a colour detector.
// Searching, it turns by `turn` degrees a picture; locked on, it faces its
// target and keeps it while it sees it (hidden for longer than hold-frames,
// it is dropped). sense-while as the colour detector's.
#include <cmath>
#include <algorithm>
#include <vector>
#include <numbers>
#include <stdexcept>

#include "../../sensors/src/colour.h"
#include "../../sensors/src/sense_while.h"
#include "eye_library.h"
#include "ves/plugin/agent.h"
#include "ves/plugin/plugin_state.h"
#include "ves/plugin/reading_noise.h"
#include "ves/plugin/reading_noise.h"
#include "ves/plugin/register.h"

namespace ves::plugins::camera {

class CameraSensor final : public plugin::DetectorSensor {
 public:
  explicit CameraSensor(const plugin::Params& p)
      : colour_(sensors::parseColour(p.text("colour"))),
        tolerance_(static_cast<float>(p.real("tolerance"))),
        range_(p.real("range")),
        fov_(p.real("fov")),
        turn_(p.real("turn") * std::numbers::pi / 180),
        eyeHeight_(p.real("height")),
        pitch_(p.real("pitch") * std::numbers::pi / 180),
        width_(static_cast<int>(p.integer("width"))),
        height_(static_cast<int>(p.integer("height-pixels"))),
        every_(static_cast<std::uint64_t>(p.integer("every"))),
        minPixels_(static_cast<int>(p.integer("min-pixels"))),
        holdFrames_(p.integer("hold-frames")),
        senseWhile_(p.text("sense-while")),
        noise_(p.real("noise")) {}

  void bind(const plugin::BindContext& ctx) override {
    senseWhile_.bind(ctx.agent);
    noise_.bind(ctx);
    phase_ = static_cast<std::uint64_t>(ctx.agent.index()) % every_;  // spread the agents' pictures over the frames
    eye_ = std::make_unique<Eye>(width_, height_, fov_, kFarthest);
  }

  void sense(const plugin::SenseContext& ctx) override {
    if (!senseWhile_.allows()) return;
    const core::World& w = ctx.world;
    const core::Vec2 o = ctx.agent.position(w);
    if (target_) {
      if (!matches(w, target_->entity) || distance(w, o, target_->entity) > range_) target_.reset();
      else refresh(w, o);
    }
    if (w.frame() % every_ != phase_) return;
    if (target_) angle_ = bearing(w, o, target_->entity);
    const core::Footprint& me = w.entities()[ctx.agent.body()].box;
    const render::EyePose pose{o.x, o.y, me.z0 + eyeHeight_, angle_, pitch_};
    const core::EntityId* ids = eye_->look(w, pose, ctx.agent.body());
    // Pixels per thing: the blobs (scratch of this thread, by entity id).
    thread_local std::vector<int> count;
    thread_local std::vector<core::EntityId> seen;
    count.assign(w.entities().size(), 0);
    seen.clear();
    for (int i = 0, n = width_ * height_; i < n; ++i)
      if (const core::EntityId e = ids[i]; e != core::kNoEntity && e < count.size() && count[e]++ == 0) seen.push_back(e);
    std::sort(seen.begin(), seen.end());  // ties go to the lowest id, whatever the order pixels came in
    if (target_) {
      if (count[target_->entity] >= minPixels_) lastSeen_ = w.frame();
      else if (holdFrames_ >= 0 && w.frame() - lastSeen_ > static_cast<std::uint64_t>(holdFrames_)) target_.reset();
      if (target_) return;
    }
    core::EntityId best = core::kNoEntity;
    int most = minPixels_ - 1;
    for (core::EntityId e : seen) {
      if (count[e] <= most || !matches(w, e) || distance(w, o, e) > range_) continue;
      if (e == ignored_ && w.frame() < ignoreUntil_) continue;
      best = e, most = count[e];
    }
    if (best == core::kNoEntity) {
      angle_ = std::fmod(angle_ + turn_, 2 * std::numbers::pi);
      return;
    }
    target_ = plugin::Detection{best, {}, 0};
    lastSeen_ = w.frame();
    refresh(w, o);
    angle_ = bearing(w, o, best);
  }

  std::optional<plugin::Detection> detection() const override { return target_; }
  void forget(std::uint64_t ignoreFrames) override {
    if (target_ && ignoreFrames) {
      ignored_ = target_->entity;
      ignoreUntil_ = lastSeen_ + ignoreFrames;
    }
    target_.reset();
  }

  bool savesState() const override { return true; }
  void saveState(plugin::PluginState& s) const override {
    s.put("angle", angle_);
    if (target_) s.put("target", static_cast<std::uint64_t>(target_->entity));
    s.put("last-seen", lastSeen_);
    s.put("ignored", static_cast<std::uint64_t>(ignored_));
    s.put("ignore-until", ignoreUntil_);
    noise_.saveState(s);
  }
  void loadState(const plugin::PluginState& s) override {
    angle_ = s.real("angle");
    target_.reset();
    if (s.has("target")) target_ = plugin::Detection{s.entity("target"), {}, 0};
    if (target_ && target_->entity == core::kNoEntity) target_.reset();
    lastSeen_ = s.natural("last-seen");
    ignored_ = s.entity("ignored");
    ignoreUntil_ = s.natural("ignore-until");
    noise_.loadState(s);
  }

 private:
  bool matches(const core::World& w, core::EntityId e) const {
    const core::Entity& en = w.entities()[e];
    return en.inGrid && en.colour.near(colour_, tolerance_);
  }
  static double distance(const core::World& w, core::Vec2 o, core::EntityId e) {
    const auto& b = w.entities()[e].box;
    return (core::Vec2{b.x, b.y} - o).length();
  }
  static double bearing(const core::World& w, core::Vec2 o, core::EntityId e) {
    const auto& b = w.entities()[e].box;
    return std::atan2(b.y - o.y, b.x - o.x);
  }
  void refresh(const core::World& w, core::Vec2 o) {
    const auto& b = w.entities()[target_->entity].box;
    target_->position = {b.x + noise_.draw(w), b.y + noise_.draw(w)};
    target_->distance = (target_->position - o).length();
  }

  static constexpr double kFarthest = 4000;  // the largest arena: one view serves every range
  core::Colour colour_;
  float tolerance_;
  double range_, fov_, turn_, eyeHeight_, pitch_;
  int width_, height_;
  std::uint64_t every_, phase_ = 0;
  int minPixels_;
  std::int64_t holdFrames_;
  sensors::SenseWhile senseWhile_;
  plugin::ReadingNoise noise_;
  std::unique_ptr<Eye> eye_;
  double angle_ = 0;
  std::optional<plugin::Detection> target_;
  std::uint64_t lastSeen_ = 0, ignoreUntil_ = 0;
  core::EntityId ignored_ = core::kNoEntity;
};

VES_PLUGIN(sensor, CameraSensor, "camera",
           "Camera: the agent's own view rendered off-screen (OSMesa) every few frames, and colour blobs found in it; "
           "the largest blob of the wanted colour is the target (a DetectorSensor, like colour-detector).",
           ves::param::text("colour", "white", "colour to find: white, dark-grey, red, grey or r,g,b"),
           ves::param::real("tolerance", 0.1, "", "largest difference per colour component that still matches", 0.0, 1.0),
           ves::param::real("range", 70, "ft", "farthest a thing may be to count", 0.1),
           ves::param::real("fov", 60, "deg", "horizontal field of view", 5.0, 170.0),
           ves::param::real("turn", 45, "deg", "turn between pictures while nothing is seen", 0.0, 360.0),
           ves::param::real("height", 0.5, "ft", "height of the eye above the agent's base", 0.0),
           ves::param::real("pitch", -5, "deg", "tilt of the view (negative: down)", -89.0, 89.0),
           ves::param::integer("width", 64, "pixels across", 4, 1024),
           ves::param::integer("height-pixels", 48, "pixels down", 4, 1024),
           ves::param::integer("every", 6, "frames between pictures", 1, 100000),
           ves::param::integer("min-pixels", 2, "pixels a blob needs to count", 1),
           ves::param::integer("hold-frames", 600, "frames a target may stay unseen before it is dropped (-1: never)", -1),
           ves::param::text("sense-while", "always", "always, LABEL or !LABEL of a binary sensor: sense only while it is on (off)"),
           ves::param::real("noise", 0, "ft", "standard deviation of Gaussian noise on each coordinate of the target's reported position (0: none)", 0.0))

}  // namespace ves::plugins::camera
