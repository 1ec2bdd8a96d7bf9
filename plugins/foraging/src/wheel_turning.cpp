#include "wheel_turning.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ves::plugins::foraging {

namespace {
double signedNormalize(double a) {
  constexpr double kPi = std::numbers::pi;
  a = std::fmod(a + kPi, 2 * kPi);
  if (a < 0) a += 2 * kPi;
  return a - kPi;
}
}  // namespace

std::pair<double, double> WheelTurning::speeds(core::Vec2 heading) {
  const double angle = signedNormalize(std::atan2(heading.y, heading.x));
  const double off = std::fabs(angle);
  const double base = std::min(heading.length(), max_);
  // One pass through the three, in this order, as the controller does: a
  // hard turn that comes within soft-turn drives on, and may then (the same
  // frame) come within no-turn and go straight.
  if (mechanism_ == hardTurn && off <= soft_) mechanism_ = softTurn;
  if (mechanism_ == softTurn) {
    if (off > hard_) mechanism_ = hardTurn;
    else if (off <= no_) mechanism_ = noTurn;
  }
  if (mechanism_ == noTurn) {
    if (off > hard_) mechanism_ = hardTurn;
    else if (off > no_) mechanism_ = softTurn;
  }
  double slow = 0, fast = 0;
  switch (mechanism_) {
    case noTurn: slow = fast = base; break;
    case softTurn: {
      const double factor = (hard_ - off) / hard_;
      slow = base - base * (1 - factor);
      fast = base + base * (1 - factor);
      break;
    }
    case hardTurn: slow = -max_, fast = max_; break;
  }
  // Turning left (a heading to the left): the left wheel is the slow one.
  return angle > 0 ? std::pair{slow, fast} : std::pair{fast, slow};
}

}  // namespace ves::plugins::foraging
