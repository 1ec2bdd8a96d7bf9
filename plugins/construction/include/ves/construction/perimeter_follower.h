#pragma once
// Following the structure's perimeter counter-clockwise (structure on the
// left), as Communicating Blocks builders do: dock at a structure block, walk
// around convex and concave corners with the perimeter rays, and at each block
// the agent lines up with, ask it whether the face beside the agent may take
// a block; if so, request the attach. A building block for controllers; the
// built-in builder uses it, and so can yours.
#include <span>
#include <utility>

#include "ves/construction/devices.h"
#include "ves/plugin/plugin_state.h"
#include "ves/plugin/sensor.h"

namespace ves::construction {

struct FollowSettings {
  double speed = 2.0;            // ft/s along the perimeter
  double overshoot = 0.12;       // ft past a convex corner before turning
  double alignTolerance = 0.25;  // ft off a block's axis that still counts as lined up
  int lostFrames = 45;           // frames without contact before giving up
};

class PerimeterFollower {
 public:
  enum class Outcome {
    following,  // on the perimeter (or docking); keep going
    obstacle,   // something that is not structure touched the agent
    lost,       // contact lost for too long (left the site)
    gaveUp,     // could not dock at the block it was sent to
  };
  struct Step {
    Outcome outcome = Outcome::following;
    core::Vec2 velocity;
    bool steering = false;  // velocity is a new heading (not a docking or corner move)
  };

  explicit PerimeterFollower(const FollowSettings& settings) : s_(settings) {}

  // Start at the structure block the agent was heading for.
  void start(core::EntityId dockTarget);
  // One frame, from the agent's position and its perimeter rays (group =
  // face), asking the blocks through the agent's link and attaching with its
  // gripper.
  Step step(BlockLink& link, Gripper& gripper, core::Vec2 position, double timestep,
            std::span<const plugin::RayReading> perimeter);
  // For the owning controller's checkpoint (keys prefixed "follow.").
  void saveState(plugin::PluginState& s) const;
  void loadState(const plugin::PluginState& s);

 private:
  Step move(Face f, double gap) const;

  FollowSettings s_;
  core::EntityId dockTarget_ = core::kNoEntity;
  bool hadContact_ = false;
  int lost_ = 0;
  Face face_ = Face::south;
  std::pair<core::EntityId, Face> asked_{core::kNoEntity, Face::east};
};

}  // namespace ves::construction
