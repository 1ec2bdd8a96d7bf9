// Virtual Force Field with the Wall-Following Method (Borenstein & Koren 1989;
// thesis Eq. 1-3). Sonar hits push, the target pulls; when the resultant turns
// more than 90 degrees away from the target the agent is in a trap and follows
// the obstacle instead, steering along the repulsion rotated by the
// wall-follow angle, until it is heading within 90 degrees of the target again.
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "ves/plugin/agent.h"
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
    double deg = p.real("wall-follow-angle");
    if (deg <= 90 || deg >= 180) throw std::invalid_argument("wall-follow-angle must lie strictly between 90 and 180 degrees");
  }

  void bind(const plugin::Agent& agent) override {
    sonar_ = &agent.requireSensor<plugin::RaySetSensor>(sensorLabel_, "avoidance 'vff'");
  }

  Vec2 steer(const core::World&, const plugin::Agent&, const plugin::SteerRequest& q) override {
    // Eq. 1: repulsion from every sonar hit except the target itself.
    Vec2 r;
    for (const plugin::RayReading& ray : sonar_->rays()) {
      if (!ray.hit || ray.hit.entity == q.targetEntity) continue;
      double d = std::max(ray.hit.distance, 0.05);
      if (influence_ > 0 && d > influence_) continue;
      r += ray.direction * (-repulsion_ / (d * d));
    }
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

  bool wallFollowing() const { return wallFollowing_; }

 private:
  std::string sensorLabel_;
  double repulsion_, alpha_, influence_;
  const plugin::RaySetSensor* sonar_ = nullptr;
  bool wallFollowing_ = false;
  Vec2 last_;
};

VES_PLUGIN(avoidance, VirtualForceField, "vff",
           "Virtual Force Field obstacle avoidance with wall-following escape from traps (thesis Eq. 1-3).",
           ves::param::text("sensor", "obstacle", "label of the agent's ray-set sensor (sonar ring) to read"),
           ves::param::real("repulsion", 1.0, "", "repelling constant F_cr", 0.0),
           ves::param::real("wall-follow-angle", 145, "deg", "rotation of the repulsion in wall-follow mode, in (90, 180)"),
           ves::param::real("influence", 0, "ft", "ignore hits farther than this (0: use every hit)", 0.0))

}  // namespace ves::plugins::algorithms
