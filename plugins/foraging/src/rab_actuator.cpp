// ARGoS's range-and-bearing actuator: the message a robot sends every frame
// (its bytes stay until changed), heard by others' sensors the next frame.
#include "site_of.h"
#include "ves/foraging/devices.h"
#include "ves/plugin/agent.h"
#include "ves/plugin/plugin_state.h"
#include "ves/plugin/register.h"

namespace ves::plugins::foraging {

class RangeAndBearingEmitter final : public ves::foraging::RangeAndBearingActuator {
 public:
  explicit RangeAndBearingEmitter(const plugin::Params& p) : data_(static_cast<std::size_t>(p.integer("message-size")), 0) {}
  void bind(const plugin::BindContext& ctx) override {
    site_ = &siteOf(ctx);
    me_ = ctx.agent.index();
  }
  void setData(std::size_t byte, std::uint8_t value) override {
    if (byte >= data_.size())
      throw std::runtime_error("range-and-bearing: byte " + std::to_string(byte) + " is beyond the message's " + std::to_string(data_.size()));
    data_[byte] = value;
  }
  void clearData() override { std::fill(data_.begin(), data_.end(), 0); }
  std::size_t messageSize() const override { return data_.size(); }
  void act(plugin::ActContext&) override { site_->send(me_, data_); }
  bool savesState() const override { return true; }
  void saveState(plugin::PluginState& s) const override {
    for (std::size_t b = 0; b < data_.size(); ++b) s.put("byte" + std::to_string(b), static_cast<std::int64_t>(data_[b]));
  }
  void loadState(const plugin::PluginState& s) override {
    for (std::size_t b = 0; b < data_.size(); ++b) data_[b] = static_cast<std::uint8_t>(s.integer("byte" + std::to_string(b)) & 0xff);
  }

 private:
  std::vector<std::uint8_t> data_;
  Site* site_ = nullptr;
  int me_ = 0;
};

VES_PLUGIN(actuator, RangeAndBearingEmitter, "range-and-bearing",
           "The range-and-bearing actuator (ARGoS range_and_bearing): the message sent every frame, heard next frame.",
           ves::param::integer("message-size", 10, "bytes a message (the foot-bot's 10)", 1, 1024))

}  // namespace ves::plugins::foraging
