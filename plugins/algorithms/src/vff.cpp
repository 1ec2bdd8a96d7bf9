// Virtual Force Field with the Wall-Following Method (Borenstein & Koren 1989;
// thesis Eq. 1-3). Sonar hits push, the target pulls; when the resultant turns
// more than 90 degrees away from the target the agent is in a trap and follows
// the obstacle instead, steering along the repulsion rotated by the
// wall-follow angle, until it is heading within 90 degrees of the target again.
//
// Two readings of that rule (mode):
//  2008: as the plugin that produced the thesis's data did it. With no target
//    the agent pulls along the velocity the physics step left it (so a bump
//    changes its course); in wall-follow mode the test compares the target
//    with that actual velocity; the escape force is the repulsion itself
//    rotated (its own magnitude); and with nothing in sonar range the agent
//    keeps the velocity it has.
//  thesis-text: as the thesis's Eq. 1-3 read: no target means the commanded
//    heading, the wall-follow test uses the last commanded direction, and the
//    escape force is a unit vector along the rotated repulsion times the
//    attraction.
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "ves/plugin/agent.h"
#include "ves/plugin/plugin_state.h"
#include "ves/plugin/register.h"

namespace ves::plugins::algorithms {
using core::Vec2;

class VirtualForceField final : public plugin::Avoidance {
 public:
  explicit VirtualForceField(const plugin::Params& p)
      : sensorLabel_(p.text("sensor")),
        repulsion_(p.real("repulsion")),
        alpha_(p.real("wall-follow-angle") * std::numbers::pi / 180),
        influence_(p.real("influence")) {
    const std::string mode = p.text("mode");
    if (mode == "thesis-text") textMode_ = true;
    else if (mode != "2008") throw std::invalid_argument("mode must be '2008' or 'thesis-text', got '" + mode + "'");
    double deg = p.real("wall-follow-angle");
    if (deg <= 90 || deg >= 180) throw std::invalid_argument("wall-follow-angle must lie strictly between 90 and 180 degrees");
  }

  void bind(const plugin::Agent& agent) override {
    sonar_ = &agent.requireSensor<plugin::RaySetSensor>(sensorLabel_, "avoidance 'vff'");
  }

  Vec2 steer(const plugin::Agent& agent, const plugin::SteerRequest& q) override {
    (void)agent;
    // Eq. 1: repulsion from every sonar hit except the target itself.
    Vec2 r;
    bool seen = false;
    for (const plugin::RayReading& ray : sonar_->rays()) {
      if (!ray.hit || ray.hit.entity == q.targetEntity) continue;
      double d = std::max(ray.hit.distance, 0.05);
      if (influence_ > 0 && d > influence_) continue;
      r += ray.direction * (-repulsion_ / (d * d));
      seen = true;
    }
    return textMode_ ? steerAsText(r, q) : steerAs2008(r, seen, q.velocity, q);
  }

  bool wallFollowing() const { return wallFollowing_; }

 private:
  Vec2 steerAs2008(Vec2 r, bool seen, Vec2 velocity, const plugin::SteerRequest& q) {
    const Vec2 moving = velocity.lengthSquared() > 1e-18 ? velocity.normalized() : q.heading;
    if (!seen) return moving;  // avoidance does not run: keep the course
    Vec2 t = q.target ? (*q.target - q.origin).normalized() * q.attraction : moving * q.attraction;
    if (t.lengthSquared() == 0) t = moving * q.attraction;
    const Vec2 force = wallFollowing_ ? velocity : r + t;
    wallFollowing_ = force.lengthSquared() > 0 && angleBetween(force, t) > std::numbers::pi / 2;
    if (wallFollowing_) t = r.rotated(alpha_);
    const Vec2 res = r + t;
    return res.lengthSquared() > 1e-18 ? res.normalized() : moving;
  }

  Vec2 steerAsText(Vec2 r, const plugin::SteerRequest& q) {
    Vec2 t = (q.target ? (*q.target - q.origin).normalized() : q.heading.normalized()) * q.attraction;
    if (t.lengthSquared() == 0) t = q.heading * q.attraction;
    const double quarter = std::numbers::pi / 2;
    if (wallFollowing_) {
      if (last_.lengthSquared() > 0 && angleBetween(last_, t) <= quarter) wallFollowing_ = false;
    } else if (Vec2 sum = r + t; sum.lengthSquared() > 0 && angleBetween(sum, t) > quarter) {
      wallFollowing_ = true;
    }
    Vec2 res = wallFollowing_ && r.lengthSquared() > 0 ? r + r.normalized().rotated(alpha_) * q.attraction : r + t;
    Vec2 dir = res.lengthSquared() > 1e-18 ? res.normalized() : q.heading;
    last_ = dir;
    return dir;
  }

  bool savesState() const override { return true; }
  void saveState(plugin::PluginState& s) const override {
    s.put("wall-following", wallFollowing_);
    s.put("last", last_);
  }
  void loadState(const plugin::PluginState& s) override {
    wallFollowing_ = s.boolean("wall-following");
    last_ = s.vec2("last");
  }

 private:
  std::string sensorLabel_;
  double repulsion_, alpha_, influence_;
  bool textMode_ = false;
  const plugin::RaySetSensor* sonar_ = nullptr;
  bool wallFollowing_ = false;
  Vec2 last_;
};

VES_PLUGIN(avoidance, VirtualForceField, "vff",
           "Virtual Force Field obstacle avoidance with wall-following escape from traps (thesis Eq. 1-3); "
           "mode 2008 (default) follows the plugin that made the thesis's data, thesis-text the thesis's wording.",
           ves::param::text("mode", "2008", "2008: the rules of the plugin that made the thesis's data; thesis-text: Eq. 1-3 as the thesis words them"),
           ves::param::text("sensor", "obstacle", "label of the agent's ray-set sensor (sonar ring) to read"),
           ves::param::real("repulsion", 1.0, "", "repelling constant F_cr", 0.0),
           ves::param::real("wall-follow-angle", 145, "deg", "rotation of the repulsion in wall-follow mode, in (90, 180)"),
           ves::param::real("influence", 0, "ft", "ignore hits farther than this (0: use every hit)", 0.0))

}  // namespace ves::plugins::algorithms
