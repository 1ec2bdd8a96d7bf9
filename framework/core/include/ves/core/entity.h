#pragma once
// The entity store: every box in a world (walls, blocks, agents, markers) as
// plain records the sensors read and the grid indexes. Meaning (block, agent,
// attached...) belongs to the world plugin, which keeps its own tags.
#include <cstdint>
#include <vector>

namespace ves::core {

using EntityId = std::uint32_t;
inline constexpr EntityId kNoEntity = ~EntityId(0);

struct Colour {
  float r = 1, g = 1, b = 1, a = 1;
  bool near(const Colour& o, float tolerance) const;
  bool operator==(const Colour&) const = default;
};

// An upright box: centre (x, y), yaw about z, half extents, and z range; or,
// when `round`, an upright cylinder of radius hx (hy equal to it).
struct Footprint {
  double x = 0, y = 0, yaw = 0;
  double hx = 0.5, hy = 0.5;
  double z0 = 0, z1 = 1;
  double cosYaw = 1, sinYaw = 0;  // cached with yaw
  bool round = false;

  void setYaw(double radians);
  bool contains(double px, double py) const;
  // Axis-aligned bounds of the (possibly rotated) box.
  void bounds(double& minX, double& minY, double& maxX, double& maxY) const;
};

enum class Motion : std::uint8_t {
  Static,     // never moves (walls, attached blocks)
  Dynamic,    // moved by physics
  Detached,   // out of physics, moved by its owner (a carried block)
};

struct Entity {
  Footprint box;
  Colour colour;
  Motion motion = Motion::Static;
  int body = -1;           // physics handle, -1 when none
  std::uint32_t tag = 0;   // owner-defined role
  bool inGrid = true;      // visible to rays and neighbour queries
};

class EntityStore {
 public:
  EntityId add(const Entity& e) {
    items_.push_back(e);
    return static_cast<EntityId>(items_.size() - 1);
  }
  Entity& operator[](EntityId id) { return items_[id]; }
  const Entity& operator[](EntityId id) const { return items_[id]; }
  std::size_t size() const { return items_.size(); }
  auto begin() const { return items_.begin(); }
  auto end() const { return items_.end(); }

 private:
  std::vector<Entity> items_;
};

}  // namespace ves::core
