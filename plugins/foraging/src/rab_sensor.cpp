// ARGoS's range-and-bearing sensor (range_and_bearing, medium): the messages
// other robots sent last frame, from those within range and in line of sight
// (no body between the two, robots and walls alike), each with its range in
// cm and bearing in the body frame, in robot order.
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
  void sense(const plugin::SenseContext& ctx) override {
    packets_.clear();
    const auto bodies = site_->robotBodies();
    const auto& self = ctx.world.entities()[ctx.agent.body()].box;
    const core::Vec2 here{self.x, self.y};
    for (std::size_t j = 0; j < bodies.size(); ++j) {
      if (static_cast<int>(j) == me_) continue;
      const std::span<const std::uint8_t> data = site_->delivered(static_cast<int>(j));
      if (data.empty()) continue;  // sent nothing
      const auto& other = ctx.world.entities()[bodies[j]].box;
      core::Vec2 to{other.x - here.x, other.y - here.y};
      const double d = to.length();
      if (d > range_ || d == 0) continue;
      // Line of sight: nothing but the two robots on the segment between them.
      const core::RayHit hit = ctx.world.cast(here, to * (1 / d), d, height_, ctx.agent.body(), bodies[j]);
      if (hit && hit.distance < d) continue;
      if (drop_ > 0 && dropRng_.uniform() < drop_) continue;
      const double range = std::max(0.0, d + noise_.draw(ctx.world));
      // Bearing in the receiver's frame, within [-pi, pi].
      const double bearing = std::atan2(-to.x * self.sinYaw + to.y * self.cosYaw, to.x * self.cosYaw + to.y * self.sinYaw);
      ves::foraging::Packet p{range * 100, bearing, std::vector<std::uint8_t>(data.begin(), data.end())};
      p.data.resize(size_, 0);
      packets_.push_back(std::move(p));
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
  std::vector<ves::foraging::Packet> packets_;
};

VES_PLUGIN(sensor, RangeAndBearingReceiver, "range-and-bearing",
           "The range-and-bearing sensor (ARGoS range_and_bearing medium): last frame's messages from robots within range "
           "and in line of sight, with range (cm) and bearing.",
           ves::param::real("range", 6, "m", "how far messages carry (the foot-bot's 6 m)", 0.0),
           ves::param::real("height", 0.07, "m", "height of the line of sight above the floor", 0.0),
           ves::param::integer("message-size", 10, "bytes a message (the foot-bot's 10)", 1, 1024),
           ves::param::integer("max-packets", 16, "messages a group controller's arrays hold a frame (the sensor hears them all)", 1, 4096),
           ves::param::real("noise", 0, "m", "standard deviation of Gaussian noise on each range (ARGoS noise_std_dev; 0: none)", 0.0),
           ves::param::real("packet-drop", 0, "", "chance each message is lost (ARGoS packet_drop_prob)", 0.0, 1.0))

}  // namespace ves::plugins::foraging
