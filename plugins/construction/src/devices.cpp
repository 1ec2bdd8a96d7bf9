// The gripper and the block link: each bound to one agent at bind(), so a
// controller can ask only for its own agent (the world's Site takes the agent
// index; a controller never sees it).
#include "ves/construction/devices.h"

#include <stdexcept>

#include "ves/plugin/agent.h"
#include "ves/plugin/register.h"
#include "ves/plugin/world_plugin.h"

namespace ves::plugins::construction {
namespace {
using ves::construction::BlockLink;
using ves::construction::Face;
using ves::construction::Gripper;
using ves::construction::SideState;
using ves::construction::Site;

Site& siteOf(const plugin::BindContext& ctx) {
  if (auto* site = dynamic_cast<Site*>(&ctx.worldPlugin)) return *site;
  throw std::runtime_error("works only in a construction world");
}

class SiteGripper final : public Gripper {
 public:
  explicit SiteGripper(const plugin::Params&) {}
  void bind(const plugin::BindContext& ctx) override {
    site_ = &siteOf(ctx);
    world_ = &ctx.world;
    agent_ = ctx.agent.index();
  }
  void pickUp(core::EntityId block) override { site_->requestPickUp(agent_, block); }

  // For group controllers' arrays: what it carries; requests that are
  // entity numbers, -1 for none (the world judges them as a controller's).
  std::vector<plugin::DeviceField> fields() const override {
    using F = plugin::DeviceField;
    return {F::reading("carried", {}, "", "the block carried (-1 when empty-handed)"),
            F::command("pick", {}, "", "pick this free block up (-1: nothing)", -1.0),
            F::command("attach", {2}, "", "attach the carried block beside this structure block's face (0 east, 1 north, "
                                          "2 west, 3 south); -1: nothing", -1.0)};
  }
  void readField(std::size_t, std::span<double> out) const override {
    const core::EntityId c = carried();
    out[0] = c == core::kNoEntity ? -1 : static_cast<double>(c);
  }
  void writeField(std::size_t k, std::span<const double> in) override {
    if (in[0] < 0) return;
    const core::EntityId e = entity(in[0], k == 1 ? "pick" : "attach");
    if (k == 1) return pickUp(e);
    if (in[1] != 0 && in[1] != 1 && in[1] != 2 && in[1] != 3)
      throw std::runtime_error("gripper: attach's face must be 0 (east), 1 (north), 2 (west) or 3 (south), got " + std::to_string(in[1]));
    attach(e, static_cast<Face>(static_cast<int>(in[1])));
  }
  void attach(core::EntityId neighbour, Face face) override { site_->requestAttach(agent_, neighbour, face); }
  core::EntityId carried() const override { return site_->carriedBy(agent_); }
  void act(plugin::ActContext&) override {}  // the world carries requests out itself
  bool acts() const override { return false; }
  bool savesState() const override { return true; }  // requests live in the world's slots

 private:
  core::EntityId entity(double v, const char* what) const {
    if (v != static_cast<double>(static_cast<std::int64_t>(v)) || v >= static_cast<double>(world_->entities().size()))
      throw std::runtime_error(std::string("gripper: ") + what + " names entity " + std::to_string(v) + ", which does not exist");
    return static_cast<core::EntityId>(v);
  }
  Site* site_ = nullptr;
  const core::World* world_ = nullptr;
  int agent_ = 0;
};

class SiteLink final : public BlockLink {
 public:
  explicit SiteLink(const plugin::Params&) {}
  void bind(const plugin::BindContext& ctx) override {
    site_ = &siteOf(ctx);
    world_ = &ctx.world;
    agent_ = ctx.agent.index();
  }
  void sense(const plugin::SenseContext&) override {}  // answers when asked
  bool senses() const override { return false; }
  bool isFreeBlock(core::EntityId e) const override { return site_->isFreeBlock(e); }
  bool isStructure(core::EntityId e) const override { return site_->isStructure(e); }
  SideState side(core::EntityId block, Face face) const override { return site_->side(agent_, block, face); }
  bool hasNeighbour(core::EntityId block, Face face) const override { return site_->hasNeighbour(block, face); }
  core::Vec2 centre(core::EntityId block) const override {
    const auto& b = world_->entities()[block].box;
    return {b.x, b.y};
  }
  double halfSize(core::EntityId block) const override { return world_->entities()[block].box.hx; }
  void touch(core::EntityId block) override { site_->touch(agent_, block); }
  bool savesState() const override { return true; }  // what is learned lives in the structure plugin

 private:
  Site* site_ = nullptr;
  const core::World* world_ = nullptr;
  int agent_ = 0;
};

}  // namespace

VES_PLUGIN(actuator, SiteGripper, "gripper",
           "The construction world's gripper: pick a touched free block up, attach the carried one beside a structure "
           "block's face.")
VES_PLUGIN(sensor, SiteLink, "block-link",
           "The construction world's link to touched blocks: what a block is, what it says about its faces, where it is.")

}  // namespace ves::plugins::construction
