#pragma once
// footbot_foraging's wheel turning: a heading vector (cm/s) to wheel speeds
// through three mechanisms with hysteresis. Going straight, a robot starts
// to turn while driving once the heading is more than no-turn off; turning
// while driving, it goes straight again within no-turn and turns on the spot
// beyond hard-turn; turning on the spot, it drives on (turning) once within
// soft-turn. Angles in rad; speeds in the heading's units.
#include <utility>

#include "ves/core/vec2.h"

namespace ves::plugins::foraging {

class WheelTurning {
 public:
  enum Mechanism : int { noTurn = 0, softTurn = 1, hardTurn = 2 };
  WheelTurning(double hardTurn, double softTurn, double noTurn, double maxSpeed)
      : hard_(hardTurn), soft_(softTurn), no_(noTurn), max_(maxSpeed) {}

  // Left and right wheel speeds for this heading; moves the mechanism on.
  std::pair<double, double> speeds(core::Vec2 heading);
  Mechanism mechanism() const { return mechanism_; }
  void setMechanism(Mechanism m) { mechanism_ = m; }

 private:
  double hard_, soft_, no_, max_;
  Mechanism mechanism_ = noTurn;
};

}  // namespace ves::plugins::foraging
