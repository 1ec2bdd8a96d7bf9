// ARGoS's range-and-bearing sensor (range_and_bearing, medium): the messages
// other robots sent last frame, from those within range and in line of sight
// (no body between the two, robots and walls alike), each with its range in
// cm and bearing in the body frame, nearest first. ARGoS hands over every
// message in range; VES at most max-packets (the nearest), so a frame costs
// O(max-packets) a robot and not O(robots): with every robot in range, 1,000
// robots made a million packets a frame.
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "site_of.h"
#include "ves/foraging/devices.h"
#include "ves/plugin/agent.h"
#include "ves/plugin/reading_noise.h"
#include "ves/plugin/plugin_state.h"
#include "ves/plugin/register.h"

namespace ves::plugins::foraging {

class RangeAndBearingReceiver final : public ves::foraging::RangeAndBearingSensor {
 public:
  explicit RangeAndBearingReceiver(const plugin::Params& p)
      : range_(p.real("range")), height_(p.real("height")), drop_(p.real("packet-drop")),
        size_(static_cast<std::size_t>(p.integer("message-size"))), rows_(static_cast<std::size_t>(p.integer("max-packets"))),
        noise_(p.real("noise")), dropRng_(0) {
    // A group controller's arrays hold max-packets x message-size numbers a
    // robot: 4096 x 1024 would be 33.5 MB a robot.
    if (size_ * rows_ > kMostNumbers)
      throw std::runtime_error("max-packets x message-size is " + std::to_string(size_ * rows_) + "; at most " +
                               std::to_string(kMostNumbers) + " (a group controller's arrays hold that many numbers a robot)");
  }
  static constexpr std::size_t kMostNumbers = 16384;
  void bind(const plugin::BindContext& ctx) override {
    site_ = &siteOf(ctx);
    me_ = ctx.agent.index();
    noise_.bind(ctx);
    dropRng_ = ctx.world.seeds().stream("range-and-bearing.drop." + std::string(ctx.label), static_cast<std::uint64_t>(me_));
  }
  // The nearest max-packets senders in range and in sight. Asked for a few
  // more than it keeps; when walls or bodies hide too many, asked again for
  // twice as many (the drop stream restarted, so each draw is the final one's).
  void sense(const plugin::SenseContext& ctx) override {
    const MessageMedium& medium = site_->medium();
    const auto bodies = site_->robotBodies();
    const auto& self = ctx.world.entities()[ctx.agent.body()].box;
    const core::Vec2 here{self.x, self.y};
    const core::Rng dropStart = dropRng_;
    std::size_t kept = 0;
    for (std::size_t ask = rows_ + 1;; ask *= 2) {
      dropRng_ = dropStart;
      kept = 0;
      medium.nearestSenders(here, range_, ask, near_);
      for (const core::Neighbour& n : near_) {
        if (kept == rows_) break;
        const std::size_t j = medium.robotOf(n);
        if (static_cast<int>(j) == me_ || n.distance == 0) continue;
        const auto& other = ctx.world.entities()[bodies[j]].box;
        const core::Vec2 to{other.x - here.x, other.y - here.y};
        // Line of sight: nothing but the two robots on the segment between them.
        const core::RayHit hit = ctx.world.cast(here, to * (1 / n.distance), n.distance, height_, ctx.agent.body(), bodies[j]);
        if (hit && hit.distance < n.distance) continue;
        if (drop_ > 0 && dropRng_.uniform() < drop_) continue;
        if (kept == chosen_.size()) chosen_.emplace_back();
        chosen_[kept++] = {j, n.distance, to};
      }
      if (kept == rows_ || near_.size() < ask) break;
    }
    packets_.resize(kept);
    for (std::size_t i = 0; i < kept; ++i) {
      const Chosen& c = chosen_[i];
      const std::span<const std::uint8_t> data = medium.heard(c.robot);
      ves::foraging::Packet& p = packets_[i];
      p.range = std::max(0.0, c.distance + noise_.draw(ctx.world)) * 100;
      // Bearing in the receiver's frame, within [-pi, pi].
      p.bearing = std::atan2(-c.to.x * self.sinYaw + c.to.y * self.cosYaw, c.to.x * self.cosYaw + c.to.y * self.sinYaw);
      p.data.assign(data.begin(), data.end());
      p.data.resize(size_, 0);
    }
  }
  std::span<const ves::foraging::Packet> packets() const override { return packets_; }
  std::size_t messageSize() const override { return size_; }
  std::size_t maxPackets() const override { return rows_; }
  bool savesState() const override { return true; }
  void saveState(plugin::PluginState& s) const override {
    noise_.saveState(s);
    s.put("drop-rng", dropRng_);
  }
  void loadState(const plugin::PluginState& s) override {
    noise_.loadState(s);
    s.rng("drop-rng", dropRng_);
  }

 private:
  double range_, height_, drop_;
  std::size_t size_, rows_;
  plugin::ReadingNoise noise_;
  core::Rng dropRng_;
  Site* site_ = nullptr;
  int me_ = 0;
  struct Chosen {
    std::size_t robot = 0;
    double distance = 0;
    core::Vec2 to;
  };
  std::vector<core::Neighbour> near_;
  std::vector<Chosen> chosen_;
  std::vector<ves::foraging::Packet> packets_;  // kept between frames, so their bytes are not allocated again
};

VES_PLUGIN(sensor, RangeAndBearingReceiver, "range-and-bearing",
           "The range-and-bearing sensor (ARGoS range_and_bearing medium): last frame's messages from the nearest max-packets "
           "robots within range and in line of sight, with range (cm) and bearing.",
           ves::param::real("range", 3, "m", "how far messages carry (the foot-bot's rab_range, 3 m in ARGoS's footbot_entity.cpp)", 0.0),
           ves::param::real("height", 0.07, "m", "height of the line of sight above the floor", 0.0),
           ves::param::integer("message-size", 10, "bytes a message (the foot-bot's 10)", 1, 1024),
           ves::param::integer("max-packets", 64, "messages heard a frame at most, the nearest (ARGoS: all in range)", 1, 4096),
           ves::param::real("noise", 0, "m", "standard deviation of Gaussian noise on each range (ARGoS noise_std_dev; 0: none)", 0.0),
           ves::param::real("packet-drop", 0, "", "chance each message is lost (ARGoS packet_drop_prob)", 0.0, 1.0))

}  // namespace ves::plugins::foraging
