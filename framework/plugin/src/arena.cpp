#include "ves/plugin/arena.h"

#include <cmath>

#include "ves/open/document_error.h"
#include "ves/open/xml_writer.h"

namespace ves::plugin {

core::WorldConfig arenaConfig(const Arena& a, double cellSize, const open::Origin& at) {
  constexpr double kMaxGridCells = 16.0 * 1024 * 1024;
  core::WorldConfig c;
  const double t = a.wallThickness;
  c.minX = -a.width / 2 - t;
  c.maxX = a.width / 2 + t;
  c.minY = -a.depth / 2 - t;
  c.maxY = a.depth / 2 + t;
  c.cellSize = cellSize;
  const double cells = std::ceil((c.maxX - c.minX) / cellSize) * std::ceil((c.maxY - c.minY) / cellSize);
  if (cells > kMaxGridCells)
    throw open::DocumentError(at.source, at.line, at.column,
                              "an arena of " + open::formatDouble(a.width) + " x " + open::formatDouble(a.depth) + " " + a.unit +
                                  " with grid-cell " + open::formatDouble(cellSize) + " needs " +
                                  std::to_string(static_cast<long long>(cells)) + " ray-grid cells; at most " +
                                  std::to_string(static_cast<long long>(kMaxGridCells)) + " (raise grid-cell)");
  return c;
}

std::array<core::EntityId, 4> addArenaWalls(core::World& w, const Arena& a) {
  const double t = a.wallThickness, hw = a.width / 2, hd = a.depth / 2, hz = a.wallHeight / 2;
  auto wall = [&](double x, double y, double hx, double hy) {
    core::BoxEntity b;
    b.body = {x, y, hz, 0, hx, hy, hz, 0, a.friction, 0, 0, 0, false};
    b.colour = a.colour;
    return w.addBox(b);
  };
  return {wall(hw + t / 2, 0, t / 2, hd + t), wall(-hw - t / 2, 0, t / 2, hd + t), wall(0, hd + t / 2, hw + t, t / 2),
          wall(0, -hd - t / 2, hw + t, t / 2)};
}

}  // namespace ves::plugin
