#include "message_medium.h"

#include "ves/core/world.h"

namespace ves::plugins::foraging {

void MessageMedium::resize(std::size_t robots) {
  outgoing_.assign(robots, {});
  heard_.assign(robots, {});
  senders_.clear();
  index_.rebuild({});
}

void MessageMedium::send(std::size_t robot, std::span<const std::uint8_t> data) { outgoing_[robot].assign(data.begin(), data.end()); }

void MessageMedium::deliver(const core::World& w, std::span<const core::EntityId> bodies) {
  heard_.swap(outgoing_);
  for (auto& m : outgoing_) m.clear();
  place(w, bodies);
}

void MessageMedium::place(const core::World& w, std::span<const core::EntityId> bodies) {
  senders_.clear();
  at_.clear();
  for (std::size_t r = 0; r < heard_.size(); ++r) {
    if (heard_[r].empty()) continue;  // sent nothing
    const auto& b = w.entities()[bodies[r]].box;
    senders_.push_back(r);
    at_.push_back({b.x, b.y});
  }
  index_.rebuild(at_);
}

void MessageMedium::nearestSenders(core::Vec2 p, double range, std::size_t most, std::vector<core::Neighbour>& out) const {
  index_.nearest(p, range, most, out);
}

}  // namespace ves::plugins::foraging
