// The construction world of the thesis: a walled arena, unit blocks, agents,
// a seed block and a target shape. It owns the rules of the world: what a
// pick-up or an attach needs, how a carried block rides, when the run is done.
#include <algorithm>
#include <cstdio>
#include <cmath>
#include <optional>
#include <sstream>
#include <unordered_map>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "construction_spec.h"
#include "placement.h"
#include "ves/construction/site.h"
#include "ves/construction/structure.h"
#include "ves/open/document_error.h"
#include "ves/open/install_layout.h"
#include "ves/open/xml_writer.h"
#include "ves/plugin/plugin_state.h"
#include "ves/plugin/arena.h"
#include "ves/plugin/register.h"
#include "ves/plugin/registry.h"

namespace ves::plugins::construction {
namespace vc = ves::construction;
using core::EntityId;
using core::kNoEntity;
using core::Vec2;

namespace {
const core::Colour kFree{1, 1, 1, 1};
const core::Colour kAttached{0.2f, 0.2f, 0.2f, 1};
const core::Colour kAgent{1, 0, 0, 1};
const core::Colour kWall{0.55f, 0.55f, 0.6f, 0.35f};

enum class Role : std::uint8_t { none, wall, freeBlock, carried, attached, agent };
}  // namespace

class ConstructionWorld final : public plugin::WorldPlugin, public vc::Site {
 public:
  explicit ConstructionWorld(const plugin::Params& p)
      : width_(p.real("arena-width")),
        depth_(p.real("arena-depth")),
        wallHeight_(p.real("wall-height")),
        wallFriction_(p.real("friction")),
        clearance_(p.real("clearance")),
        spacing_(p.real("spacing")),
        wallMargin_(p.real("wall-margin")),
        floorDamping_(p.real("floor-damping")),
        reach_(p.real("reach")),
        cellSize_(p.real("grid-cell")),
        placement2008_(p.text("placement") == "2008") {}

  std::vector<std::string> partNames() const override { return constructionParts(); }
  std::vector<std::string> faultNames() const override { return {"message-loss", "misread"}; }

  // The thesis's agents: they know where they are, move in any direction
  // without turning, pick blocks up and ask the blocks they touch.
  std::vector<open::PluginUse> equipment() const override {
    return {plugin::device("sensor", "position", "positioning"), plugin::device("sensor", "link", "block-link"),
            plugin::device("actuator", "drive", "holonomic"), plugin::device("actuator", "gripper", "gripper")};
  }

  core::WorldConfig configure(const open::Scenario& s, const plugin::Registry& registry) override {
    spec_ = ConstructionSpec::fromScenario(s);
    shape_ = loadShape(spec_.shape, s.directory);
    const open::Origin& at = spec_.shape.origin;
    auto fail = [&](const std::string& why) { return open::DocumentError(at.source, at.line, at.column, why); };
    const open::PluginUse& su = spec_.structure;
    const plugin::PluginInfo& info = registry.requirePart("structure", su.plugin, su.origin);
    auto params = plugin::Params::resolve(info.params, su, "structure (" + su.plugin + ")");
    std::unique_ptr<plugin::Plugin> made = info.create(params);
    auto* st = dynamic_cast<vc::Structure*>(made.get());
    if (!st) throw open::DocumentError(su.origin.source, su.origin.line, su.origin.column, "structure (" + su.plugin + ") is not a structure plugin");
    made.release();
    structure_.reset(st);
    if (auto why = shape_.problem(structure_->acceptsHoles()))
      throw fail("shape cannot be built: " + *why +
                 (why->find("hole") != std::string::npos ? " (structure 'ordered-holes' builds shapes with holes)" : ""));
    const BlockSettings& blocks = spec_.blocks;
    if (blocks.count < shape_.size() - 1)
      throw fail("the shape needs " + std::to_string(shape_.size() - 1) + " free blocks besides the seed; <blocks count> is " +
                 std::to_string(blocks.count));
    blockSize_ = blocks.size;
    for (vc::Cell c : shape_.cells()) {
      Vec2 p = cellCentre(c);
      if (std::fabs(p.x) + blockSize_ / 2 > width_ / 2 - blockSize_ || std::fabs(p.y) + blockSize_ / 2 > depth_ / 2 - blockSize_)
        throw fail("shape cell " + vc::cellText(c) + " lies outside the arena or against its wall");
    }

    if (2 * wallMargin_ + spacing_ > std::min(width_, depth_)) {
      const open::Origin& w = s.world.origin;
      throw open::DocumentError(w.source, w.line, w.column,
                                "world (construction): wall-margin " + open::formatDouble(wallMargin_) +
                                    " leaves no room to place blocks and agents in a " + open::formatDouble(width_) + " x " +
                                    open::formatDouble(depth_) + " arena");
    }
    if (placement2008_) {
      double reach = 0;
      for (vc::Cell cell : shape_.cells()) reach = std::max({reach, std::fabs(cellCentre(cell).x), std::fabs(cellCentre(cell).y)});
      const std::string why = Placement::why2008CannotHold(std::min(width_, depth_) / 2, reach + blockSize_ / 2,
                                                           std::max(blockSize_, largestAgent(s)) / 2);
      const open::Origin& w = s.world.origin;
      if (!why.empty()) throw open::DocumentError(w.source, w.line, w.column, "world (construction): placement=\"2008\" " + why);
    }
    core::WorldConfig c = plugin::arenaConfig(arena(), cellSize_, s.world.origin);
    // ground, four walls, the seed and the free blocks, the agents
    c.bodies = 5 + 1 + static_cast<std::size_t>(blocks.count) + static_cast<std::size_t>(s.agentCount());
    return c;
  }

  std::vector<EntityId> build(plugin::BuildContext& ctx) override {
    core::World& w = ctx.world;
    const open::Scenario& s = ctx.scenario;
    world_ = &w;
    for (EntityId id : plugin::addArenaWalls(w, arena())) remember(id, Role::wall);
    const double hw = width_ / 2, hd = depth_ / 2;

    const double hb = blockSize_ / 2;
    const BlockSettings& blocks = spec_.blocks;
    auto blockBody = [&](Vec2 p, double mass) {
      core::BoxEntity b;
      b.body = {p.x, p.y, hb, 0, hb, hb, hb, mass, blocks.friction, blocks.restitution, floorDamping_, floorDamping_, true};
      return b;
    };
    // The seed block: attached from the start.
    core::BoxEntity seed = blockBody(cellCentre({0, 0}), 0);
    seed.colour = kAttached;
    EntityId seedId = w.addBox(seed);
    remember(seedId, Role::attached);
    cellOfEntity_[seedId] = {0, 0};
    filled_.assign(static_cast<std::size_t>(shape_.boxCells()), kNoEntity);
    filled_[static_cast<std::size_t>(shape_.index({0, 0}))] = seedId;
    filledCount_ = 1;
    try {
      structure_->start({shape_, w.seeds(), s.agentCount(), spec_.messageLoss, spec_.misread});
    } catch (const std::runtime_error& e) {
      const open::Origin& at = spec_.structure.origin;
      throw open::DocumentError(at.source, at.line, at.column, "structure (" + spec_.structure.plugin + "): " + e.what());
    }

    vc::Cell lo = shape_.min(), hi = shape_.max();
    Keepout keep{cellCentre(lo).x - hb - clearance_, cellCentre(lo).y - hb - clearance_,
                 cellCentre(hi).x + hb + clearance_, cellCentre(hi).y + hb + clearance_};
    if (placement2008_) keep = {-Placement::k2008KeepOut, -Placement::k2008KeepOut, Placement::k2008KeepOut, Placement::k2008KeepOut};
    Placement place(-hw + wallMargin_, -hd + wallMargin_, hw - wallMargin_, hd - wallMargin_, keep, spacing_);
    auto next = [&](core::Rng& rng, const char* what, int i) {
      return placement2008_ ? place.next2008(rng, what, i) : place.next(rng, what, i);
    };
    core::Rng blockRng = w.seeds().stream("placement.blocks");
    core::Rng agentRng = w.seeds().stream("placement.agents");
    try {
      for (int i = 0; i < blocks.count; ++i) {
        core::BoxEntity b = blockBody(next(blockRng, "block", i), blocks.mass);
        b.colour = kFree;
        remember(w.addBox(b), Role::freeBlock);
      }
      freeCount_ = blocks.count;
      const std::vector<Vec2> spots = agentSpots(s, place, agentRng, placement2008_);
      std::vector<EntityId> agents;
      for (int first = 0; const open::AgentSettings& g : s.groups) {
        const double ha = g.size / 2;
        const bool round = g.shape == "cylinder";
        for (int j = 0; j < g.count; ++j) {
          const Vec2 p = spots[static_cast<std::size_t>(first + j)];
          const double yaw = g.poses.empty() ? 0 : g.poses[static_cast<std::size_t>(j)].heading * std::numbers::pi / 180;
          core::BoxEntity a;
          // Box agents never rotate: their sensors are fixed to world axes.
          // Round ones are wheeled robots that turn (a differential drive's).
          a.body = {p.x, p.y, ha, yaw, ha, ha, ha, g.mass, blocks.friction, 0, 0, 0, round, round};
          a.colour = kAgent;
          EntityId id = w.addBox(a);
          remember(id, Role::agent);
          agents.push_back(id);
        }
        first += g.count;
      }
      agentBodies_ = agents;
      carrying_.assign(agents.size(), kNoEntity);
      score_.assign(agents.size(), 0);
      pickUpRequests_.assign(agents.size(), {});
      attachRequests_.assign(agents.size(), {});
      for (const open::AgentSettings& g : s.groups) agentTop_.insert(agentTop_.end(), static_cast<std::size_t>(g.count), g.size);
      w.addSystem(core::WritePhase::act, "construction.pick-up", [this](core::World&) { pickUps(); });
      w.addSystem(core::WritePhase::post, "construction.attach", [this](core::World&) { post(); });
      return agents;
    } catch (const std::runtime_error& e) {
      throw open::DocumentError(s.world.origin.source, s.world.origin.line, s.world.origin.column, e.what());
    }
  }

  bool completed() const override { return filledCount_ == shape_.size(); }
  std::optional<std::string> cannotComplete(std::span<const std::uint8_t> failed) const override {
    if (!broken_.empty()) return broken_;
    int usable = freeCount_, lost = 0;
    for (std::size_t a = 0; a < carrying_.size(); ++a)
      if (carrying_[a] != kNoEntity) (a < failed.size() && failed[a] ? lost : usable) += 1;
    const int needed = shape_.size() - filledCount_;
    if (usable < needed)
      return "only " + std::to_string(usable) + " blocks are left for the " + std::to_string(needed) + " cells still empty (" +
             std::to_string(lost) + " on failed agents)";
    return std::nullopt;
  }
  std::string progressText() const override {
    return std::to_string(filledCount_ - 1) + " of " + std::to_string(shape_.size() - 1) + " blocks placed";
  }
  std::string progressBrief() const override {
    return "blocks " + std::to_string(filledCount_ - 1) + "/" + std::to_string(shape_.size() - 1);
  }
  // The thesis's measure first: it is what `ves report` tabulates by default.
  std::vector<plugin::MetricSpec> metrics() const override {
    using Scope = plugin::MetricSpec::Scope;
    return {{"time_to_completion", "frames", "frames until the last block attached (completed runs only)"},
            {"blocks_placed", "blocks", "blocks attached to the structure (each agent's: those it attached)", Scope::agent},
            {"blocks_total", "blocks", "blocks the shape needs besides the seed"},
            {"holding", "", "carrying a block (share of agents carrying one)", Scope::agent, true, true}};
  }
  void measure(std::uint64_t frame, plugin::MetricValues& out) const override {
    if (completed()) out.set(0, static_cast<double>(frame));
    out.set(2, shape_.size() - 1);
    for (std::size_t a = 0; a < score_.size(); ++a) {
      out.setAgent(1, a, score_[a]);
      out.setAgent(3, a, carrying_[a] != kNoEntity ? 1 : 0);
    }
  }

  plugin::EntityRole roleOf(EntityId id) const override {
    const Role r = role(id);
    return r == Role::wall ? plugin::EntityRole::wall : r == Role::carried ? plugin::EntityRole::carried : plugin::EntityRole::plain;
  }

  std::vector<plugin::VisualOverlay> overlays() const override {
    return {{"dataline", "each attached block's faces coloured by side state (thesis Figure 10)"}};
  }

  // Shape cells shaded on the floor (thesis Figure 15), a mark on the seed,
  // and on request the data line: each attached block's faces coloured by
  // side state (Figure 10) along its top edges.
  void visuals(const plugin::VisualRequest& request, plugin::Visuals& out) const override {
    out.unit = "ft";
    // Only what the picture holds: once every block is placed no free (or carried) block is left.
    if (std::any_of(roles_.begin(), roles_.end(), [](Role r) { return r == Role::freeBlock || r == Role::carried; }))
      out.legend.push_back({"free block", kFree});
    out.legend.push_back({"structure", kAttached});
    const bool dataline = request.wants("dataline");
    if (dataline)
      out.legend.insert(out.legend.end(), {{"side: attachable", {0.1f, 0.85f, 0.1f, 1}}, {"side: forbidden", {0.9f, 0.1f, 0.1f, 1}}});
    const float h = static_cast<float>(blockSize_ / 2);
    for (vc::Cell c : shape_.cells())
      out.quads.push_back({cellCentre(c), {h * 0.96, h * 0.96}, 0.002, {0.82f, 0.82f, 0.86f, 1}});
    out.quads.push_back({cellCentre({0, 0}), {h * 0.4, h * 0.4}, blockSize_ + 0.004, {0, 0, 0, 1}});
    if (!dataline) return;
    const double z = blockSize_ + 0.01, e = blockSize_ / 2 * 0.9;
    for (const auto& [entity, cell] : cellOfEntity_) {
      const Vec2 p = cellCentre(cell);
      for (vc::Face f : vc::kFaces) {
        const vc::SideState st = structure_->side(cell, f);
        const core::Colour colour = st == vc::SideState::attachable ? core::Colour{0.1f, 0.85f, 0.1f, 1}
                                  : st == vc::SideState::forbidden  ? core::Colour{0.9f, 0.1f, 0.1f, 1}
                                                                    : core::Colour{0.6f, 0.6f, 0.6f, 1};
        const Vec2 n{double(vc::offset(f).x), double(vc::offset(f).y)}, t{-n.y, n.x};
        out.segments.push_back({p + n * e + t * e, p + n * e - t * e, z, colour});
      }
    }
  }

  // Site
  bool isFreeBlock(EntityId e) const override { return role(e) == Role::freeBlock; }
  bool isStructure(EntityId e) const override { return role(e) == Role::attached; }
  vc::SideState side(EntityId block, vc::Face f) const override {
    if (!isStructure(block)) return vc::SideState::notAttachable;
    return structure_->side(cellOfEntity_.at(block), f);
  }
  vc::SideState side(int agent, EntityId block, vc::Face f) const override {
    if (!isStructure(block)) return vc::SideState::notAttachable;
    return structure_->side(agent, cellOfEntity_.at(block), f);
  }
  void touch(int agent, EntityId block) override {
    if (isStructure(block)) structure_->touch(agent, cellOfEntity_.at(block), world_->frame());
  }
  bool hasNeighbour(EntityId block, vc::Face f) const override {
    if (!isStructure(block)) return false;
    int i = shape_.index(cellOfEntity_.at(block) + vc::offset(f));
    return i >= 0 && filled_[static_cast<std::size_t>(i)] != kNoEntity;
  }
  EntityId carriedBy(int agent) const override { return carrying_[static_cast<std::size_t>(agent)]; }
  // Controllers run in parallel: each agent queues into its own slot, and the
  // slots are judged in agent order, as if the agents had asked one by one.
  void requestPickUp(int agent, EntityId block) override {
    pickUpRequests_[static_cast<std::size_t>(agent)].push_back({agent, block});
  }
  void requestAttach(int agent, EntityId neighbour, vc::Face f) override {
    attachRequests_[static_cast<std::size_t>(agent)].push_back({agent, neighbour, f});
  }

  Vec2 cellCentre(vc::Cell c) const { return {c.x * blockSize_, c.y * blockSize_}; }

  // The structure plugin's state goes with the world's (keys "structure.").
  bool savesState() const override { return structure_->savesState(); }
  void saveState(plugin::PluginState& s) const override {
    for (std::size_t e = 0; e < roles_.size(); ++e) s.put("role" + std::to_string(e), static_cast<int>(roles_[e]));
    s.put("roles", static_cast<std::uint64_t>(roles_.size()));
    std::vector<std::pair<EntityId, vc::Cell>> cells(cellOfEntity_.begin(), cellOfEntity_.end());
    std::sort(cells.begin(), cells.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::string text;
    for (const auto& [e, c] : cells) text += (text.empty() ? "" : " ") + std::to_string(e) + ":" + std::to_string(c.x) + "," + std::to_string(c.y);
    s.put("cells", text);
    s.put("filled", plugin::idList(filled_));
    s.put("filled-count", filledCount_);
    s.put("free-count", freeCount_);
    s.put("broken", broken_);
    s.put("carrying", plugin::idList(carrying_));
    std::string scores;
    for (int v : score_) scores += (scores.empty() ? "" : " ") + std::to_string(v);
    s.put("scores", scores);
    plugin::PluginState inner;
    structure_->saveState(inner);
    for (const auto& [k, v] : inner.entries()) s.put("structure." + k, v);
  }
  void loadState(const plugin::PluginState& s) override {
    const std::uint64_t n = s.natural("roles");
    if (n > s.entityCount()) throw std::runtime_error("state value 'roles' is more than the world's entities");
    std::vector<Role> roles(n, Role::none);
    for (std::size_t e = 0; e < n; ++e) {
      const std::int64_t r = s.integer("role" + std::to_string(e));
      if (r < 0 || r > static_cast<int>(Role::agent)) throw std::runtime_error("state value 'role" + std::to_string(e) + "' is not a role");
      roles[e] = static_cast<Role>(r);
    }
    std::unordered_map<EntityId, vc::Cell> cells;
    std::istringstream cellText(s.text("cells"));
    for (std::string item; cellText >> item;) {
      unsigned long e = 0;
      int x = 0, y = 0;
      if (std::sscanf(item.c_str(), "%lu:%d,%d", &e, &x, &y) != 3 || e >= s.entityCount() || !shape_.contains({x, y}))
        throw std::runtime_error("state value 'cells' is malformed");
      cells[static_cast<EntityId>(e)] = {x, y};
    }
    const auto filled = plugin::entityList(s, "filled"), carrying = plugin::entityList(s, "carrying");
    if (filled.size() != filled_.size() || carrying.size() != carrying_.size())
      throw std::runtime_error("the world state is for another shape or agent count");
    roles_ = std::move(roles);
    cellOfEntity_ = std::move(cells);
    filled_ = filled;
    carrying_ = carrying;
    filledCount_ = static_cast<int>(s.integer("filled-count"));
    freeCount_ = static_cast<int>(s.integer("free-count"));
    broken_ = s.text("broken");
    std::istringstream scores(s.text("scores"));
    for (int& v : score_)
      if (!(scores >> v)) throw std::runtime_error("state value 'scores' is malformed");
    plugin::PluginState inner;
    inner.setEntityCount(s.entityCount());
    for (const auto& [k, v] : s.entries())
      if (k.rfind("structure.", 0) == 0) inner.setEntry(k.substr(10), v);
    structure_->loadState(inner);
  }

 private:
  struct PickUp { int agent; EntityId block; };
  struct Attach { int agent; EntityId neighbour; vc::Face face; };

  plugin::Arena arena() const { return {width_, depth_, wallHeight_, 1.0, wallFriction_, kWall, "ft"}; }
  Role role(EntityId e) const { return e < roles_.size() ? roles_[e] : Role::none; }
  void remember(EntityId e, Role r) {
    if (roles_.size() <= e) roles_.resize(e + 1, Role::none);
    roles_[e] = r;
  }
  Vec2 centre(EntityId e) const { return {world_->entities()[e].box.x, world_->entities()[e].box.y}; }

  void pickUps() {
    for (auto& slot : pickUpRequests_) {
      for (const PickUp& r : slot) {
        auto a = static_cast<std::size_t>(r.agent);
        if (carrying_[a] != kNoEntity || !isFreeBlock(r.block)) continue;
        if ((centre(r.block) - centre(agentBodies_[a])).length() > reach_) continue;
        world_->detach(r.block);
        remember(r.block, Role::carried);
        --freeCount_;
        carrying_[a] = r.block;
        ride(r.agent);
        world_->log().add({world_->frame(), "pick-up", r.agent, r.block, 0, 0, {}});
      }
      slot.clear();
    }
  }

  // A carried block sits on its agent, above every floor-level ray.
  void ride(int agent) {
    EntityId b = carrying_[static_cast<std::size_t>(agent)];
    Vec2 p = centre(agentBodies_[static_cast<std::size_t>(agent)]);
    const double top = agentTop_[static_cast<std::size_t>(agent)];
    world_->place(b, p.x, p.y, 0, top, top + blockSize_);
  }

  bool cellClear(vc::Cell c, int agent) const {
    Vec2 p = cellCentre(c);
    const double h = blockSize_ / 2 - 0.05;
    EntityId self = agentBodies_[static_cast<std::size_t>(agent)];
    EntityId carried = carrying_[static_cast<std::size_t>(agent)];
    bool clear = true;
    world_->grid().forEachInBox(p.x - h, p.y - h, p.x + h, p.y + h, [&](EntityId id) {
      if (id == self || id == carried || !clear) return;
      const core::Footprint& b = world_->entities()[id].box;
      if (b.z0 > 0.5 * blockSize_) return;  // above the floor layer
      double x0, y0, x1, y1;
      b.bounds(x0, y0, x1, y1);
      if (x1 > p.x - h && x0 < p.x + h && y1 > p.y - h && y0 < p.y + h) clear = false;
    });
    return clear;
  }

  // The separation rule, checked on the world's own map: a block that leaves
  // an empty shape cell between itself and a block further along its row or
  // column makes the structure impossible to finish (the gap could only be
  // filled by sliding a block into a one-wide slot). Only stale or wrong
  // knowledge (faults, hop latency) can do it.
  std::string gapBeside(vc::Cell c) const {
    for (vc::Face f : vc::kFaces) {
      const vc::Cell step = vc::offset(f);
      if (!shape_.contains(c + step) || isFilled(c + step)) continue;
      for (vc::Cell n = c + step + step; shape_.contains(n); n = n + step)
        if (isFilled(n))
          return "the block at " + vc::cellText(c) + " left shape cell " + vc::cellText(c + step) + " empty between it and " +
                 vc::cellText(n) + " (separation rule broken)";
    }
    return {};
  }
  bool isFilled(vc::Cell c) const { return filled_[static_cast<std::size_t>(shape_.index(c))] != kNoEntity; }

  void post() {
    for (auto& slot : attachRequests_) {
      for (const Attach& r : slot) {
        auto a = static_cast<std::size_t>(r.agent);
        EntityId block = carrying_[a];
        if (block == kNoEntity || !isStructure(r.neighbour)) continue;
        vc::Cell cell = cellOfEntity_.at(r.neighbour) + vc::offset(r.face);
        if (!shape_.contains(cell) || filled_[static_cast<std::size_t>(shape_.index(cell))] != kNoEntity) continue;
        if (structure_->side(r.agent, cellOfEntity_.at(r.neighbour), r.face) != vc::SideState::attachable) continue;
        if (!cellClear(cell, r.agent)) continue;
        Vec2 p = cellCentre(cell);
        world_->makeStatic(block, p.x, p.y, 0);
        world_->entities()[block].colour = kAttached;
        remember(block, Role::attached);
        cellOfEntity_[block] = cell;
        filled_[static_cast<std::size_t>(shape_.index(cell))] = block;
        ++filledCount_;
        carrying_[a] = kNoEntity;
        ++score_[a];
        // The agent was standing in the cell; it steps back out of it.
        Vec2 back = cellCentre(cell + vc::offset(r.face));
        world_->place(agentBodies_[a], back.x, back.y, world_->entities()[agentBodies_[a]].box.yaw, 0, agentTop_[a]);
        structure_->attached(cell, world_->frame(), r.agent);
        if (broken_.empty()) broken_ = gapBeside(cell);
        // News due now (all of it, with no hop latency) reaches the structure
        // before the next request of this frame is judged: two agents must not
        // both be allowed one row's two ends in the same frame.
        structure_->deliver(world_->frame());
        world_->log().add({world_->frame(), "attach", r.agent, block, cell.x, cell.y, {}});
        if (completed()) world_->log().add({world_->frame(), "completed", -1, kNoEntity, 0, 0, {}});
      }
      slot.clear();
    }
    structure_->deliver(world_->frame());
    for (std::size_t a = 0; a < carrying_.size(); ++a)
      if (carrying_[a] != kNoEntity) ride(static_cast<int>(a));
  }

  double width_, depth_, wallHeight_, wallFriction_, clearance_, spacing_, wallMargin_, floorDamping_, reach_, cellSize_;
  bool placement2008_;
  double blockSize_ = 1;
  std::vector<double> agentTop_;  // by agent: its height, where a carried block rides
  ConstructionSpec spec_;
  vc::Shape shape_;
  std::unique_ptr<vc::Structure> structure_;
  core::World* world_ = nullptr;
  std::vector<Role> roles_;
  std::unordered_map<EntityId, vc::Cell> cellOfEntity_;
  std::vector<EntityId> filled_;  // by shape index
  int filledCount_ = 0;
  int freeCount_ = 0;
  std::string broken_;  // why the separation rule no longer holds, once it does not
  std::vector<EntityId> agentBodies_;
  std::vector<EntityId> carrying_;
  std::vector<int> score_;
  std::vector<std::vector<PickUp>> pickUpRequests_;  // by agent
  std::vector<std::vector<Attach>> attachRequests_;
};

VES_PLUGIN(world, ConstructionWorld, "construction",
           "Walled arena with unit blocks, agents and a seed block; agents build the target shape.",
           ves::param::real("arena-width", 51, "ft", "inner width of the arena (x)", 4.0, 4000.0),
           ves::param::real("arena-depth", 51, "ft", "inner depth of the arena (y)", 4.0, 4000.0),
           ves::param::real("wall-height", 51, "ft", "height of the walls", 0.1),
           ves::param::real("friction", 0.5, "", "friction of walls", 0.0),
           ves::param::real("clearance", 1.6, "ft", "free margin around the shape's bounding box at placement", 0.0),
           ves::param::real("spacing", 1.1, "ft", "least centre gap between placed blocks and agents (per axis)", 1.0),
           ves::param::real("wall-margin", 1.5, "ft", "least distance from a wall to a placed centre", 0.5),
           ves::param::real("floor-damping", 0.9, "1/s", "floor friction on free blocks, as linear damping", 0.0, 1.0),
           ves::param::real("reach", 1.5, "ft", "largest centre distance at which an agent can pick up a block", 0.5),
           ves::param::real("grid-cell", 2.0, "ft", "cell size of the ray grid", 0.25, 8.0),
           ves::param::text("placement", "uniform",
                            "start positions: uniform (anywhere inside wall-margin, outside the shape's box and clearance) or 2008 "
                            "(the 2008 plugin's: a 0.5 ft grid within +-20.5 ft, the band near each axis twice as dense, outside "
                            "+-5.1 ft; clearance and wall-margin unused)",
                            {"uniform", "2008"}))

}  // namespace ves::plugins::construction
