#include "ves/core/entity.h"

#include <cmath>

namespace ves::core {

bool Colour::near(const Colour& o, float tolerance) const {
  return std::fabs(r - o.r) <= tolerance && std::fabs(g - o.g) <= tolerance && std::fabs(b - o.b) <= tolerance;
}

void Footprint::setYaw(double radians) {
  yaw = radians;
  cosYaw = std::cos(radians);
  sinYaw = std::sin(radians);
}

bool Footprint::contains(double px, double py) const {
  double dx = px - x, dy = py - y;
  if (round) return dx * dx + dy * dy <= hx * hx;
  double lx = cosYaw * dx + sinYaw * dy;
  double ly = -sinYaw * dx + cosYaw * dy;
  return std::fabs(lx) <= hx && std::fabs(ly) <= hy;
}

void Footprint::bounds(double& minX, double& minY, double& maxX, double& maxY) const {
  double ex = round ? hx : std::fabs(cosYaw) * hx + std::fabs(sinYaw) * hy;
  double ey = round ? hx : std::fabs(sinYaw) * hx + std::fabs(cosYaw) * hy;
  minX = x - ex;
  maxX = x + ex;
  minY = y - ey;
  maxY = y + ey;
}

}  // namespace ves::core
