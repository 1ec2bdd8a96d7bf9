#pragma once
// The range-and-bearing medium: what each robot sends this frame reaches the
// listeners next frame. At the end of a frame (the world's post phase) the
// messages sent become the ones heard, and the senders' positions go into a
// k-d tree, so a listener finds its nearest senders in O(log n + k) instead of
// asking every robot (quadratic in the robots, 2.4 s a frame for 1,000 robots
// hearing each other).
#include <cstdint>
#include <span>
#include <vector>

#include "ves/core/entity.h"
#include "ves/core/point_index.h"

namespace ves::core {
class World;
}

namespace ves::plugins::foraging {

class MessageMedium {
 public:
  void resize(std::size_t robots);
  void send(std::size_t robot, std::span<const std::uint8_t> data);
  // This frame's messages become the heard ones; senders are found where their bodies are now.
  void deliver(const core::World& w, std::span<const core::EntityId> bodies);

  // Up to `most` senders within `range` of p, nearest first (ties: lower robot).
  void nearestSenders(core::Vec2 p, double range, std::size_t most, std::vector<core::Neighbour>& out) const;
  std::size_t robotOf(const core::Neighbour& n) const { return senders_[n.id]; }
  std::span<const std::uint8_t> heard(std::size_t robot) const { return heard_[robot]; }
  std::size_t robots() const { return heard_.size(); }

  // For a checkpoint: the heard messages are restored, then placed again.
  void setHeard(std::size_t robot, std::vector<std::uint8_t> data) { heard_[robot] = std::move(data); }
  void place(const core::World& w, std::span<const core::EntityId> bodies);

 private:
  std::vector<std::vector<std::uint8_t>> outgoing_, heard_;  // by robot: sent this frame; sent last frame
  std::vector<std::size_t> senders_;                        // by point of the index: the robot
  std::vector<core::Vec2> at_;                              // by point: where; kept so a frame allocates nothing
  core::PointIndex index_;
};

}  // namespace ves::plugins::foraging
