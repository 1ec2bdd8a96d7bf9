// Communicating Blocks (Werfel & Nagpal 2006): every attached block keeps the
// shape, its own cell, what it has heard about which cells are filled, and a
// state for each face. A new block copies its neighbour's knowledge and tells
// its neighbours; they pass news on to theirs. Side states follow from what a
// block knows, with the separation rule: no block may join a row (or column)
// in which it would leave an empty shape cell between itself and a block
// further along, since that gap could only be filled by sliding a block into a
// one-wide slot. With <faults message-loss> each message is lost with that
// chance (its own random stream), and a block that never hears of a
// neighbour's news can answer from a stale map.
#include <deque>
#include <optional>
#include <stdexcept>
#include <vector>

#include "ves/construction/structure.h"
#include "ves/plugin/plugin_state.h"
#include "ves/plugin/register.h"

namespace ves::plugins::algorithms {
namespace vc = ves::construction;

class CommunicatingBlocks final : public vc::Structure {
 public:
  explicit CommunicatingBlocks(const plugin::Params& p) : latency_(static_cast<std::uint64_t>(p.integer("hop-latency"))) {}

  void start(const vc::StructureStart& start) override {
    shape_ = start.shape;
    loss_ = start.messageLoss;
    lossRng_ = start.seeds.stream("faults.message-loss");
    blockAt_.assign(static_cast<std::size_t>(shape_.boxCells()), -1);
    blocks_.clear();
    messages_.clear();
    Block seed;
    seed.cell = {0, 0};
    seed.known.assign(static_cast<std::size_t>(shape_.boxCells()), 0);
    seed.known[static_cast<std::size_t>(shape_.index(seed.cell))] = 1;
    add(std::move(seed));
  }

  void attached(vc::Cell cell, std::uint64_t frame, int) override {
    // Learn the shape and the structure from an attached neighbour.
    std::optional<int> from;
    for (vc::Face f : vc::kFaces)
      if (int n = blockIndex(cell + vc::offset(f)); n >= 0) {
        from = n;
        break;
      }
    if (!from) throw std::logic_error("a block joined at " + vc::cellText(cell) + " with no attached neighbour");
    Block b;
    b.cell = cell;
    b.known = blocks_[static_cast<std::size_t>(*from)].known;
    b.known[static_cast<std::size_t>(shape_.index(cell))] = 1;
    int me = add(std::move(b));
    for (vc::Face f : vc::kFaces)
      if (int n = blockIndex(cell + vc::offset(f)); n >= 0) send(n, me, shape_.index(cell), frame + latency_);
  }

  void deliver(std::uint64_t frame) override {
    // With zero latency news floods the whole structure within this call.
    while (!messages_.empty() && messages_.front().due <= frame) {
      Message m = messages_.front();
      messages_.pop_front();
      Block& b = blocks_[static_cast<std::size_t>(m.to)];
      if (b.known[static_cast<std::size_t>(m.cell)]) continue;
      b.known[static_cast<std::size_t>(m.cell)] = 1;
      updateSides(b);
      for (vc::Face f : vc::kFaces)
        if (int n = blockIndex(b.cell + vc::offset(f)); n >= 0 && n != m.from) send(n, m.to, m.cell, frame + latency_);
    }
  }

  vc::SideState side(vc::Cell block, vc::Face face) const override {
    int i = blockIndex(block);
    if (i < 0) return vc::SideState::notAttachable;
    return blocks_[static_cast<std::size_t>(i)].sides[static_cast<int>(face)];
  }

  bool savesState() const override { return true; }
  void saveState(plugin::PluginState& s) const override {
    s.put("blocks", static_cast<std::uint64_t>(blocks_.size()));
    for (std::size_t i = 0; i < blocks_.size(); ++i) {
      const Block& b = blocks_[i];
      const std::string k = "block" + std::to_string(i) + ".";
      s.put(k + "cell-x", b.cell.x);
      s.put(k + "cell-y", b.cell.y);
      s.putFlags(k + "known", b.known);
      for (int f = 0; f < 4; ++f) s.put(k + "side" + std::to_string(f), static_cast<int>(b.sides[f]));
    }
    s.put("loss-rng", lossRng_);
    s.put("messages", static_cast<std::uint64_t>(messages_.size()));
    for (std::size_t i = 0; i < messages_.size(); ++i) {
      const Message& m = messages_[i];
      const std::string k = "message" + std::to_string(i) + ".";
      s.put(k + "to", m.to);
      s.put(k + "from", m.from);
      s.put(k + "cell", m.cell);
      s.put(k + "due", m.due);
    }
  }
  void loadState(const plugin::PluginState& s) override {
    blocks_.clear();
    blockAt_.assign(static_cast<std::size_t>(shape_.boxCells()), -1);
    const std::uint64_t n = s.natural("blocks");
    for (std::uint64_t i = 0; i < n; ++i) {
      const std::string k = "block" + std::to_string(i) + ".";
      Block b;
      b.cell = {static_cast<int>(s.integer(k + "cell-x")), static_cast<int>(s.integer(k + "cell-y"))};
      if (shape_.index(b.cell) < 0) throw std::runtime_error("state of block " + std::to_string(i) + " does not fit the shape");
      b.known = s.flags(k + "known", static_cast<std::size_t>(shape_.boxCells()));
      for (int f = 0; f < 4; ++f) {
        const std::int64_t side = s.integer(k + "side" + std::to_string(f));
        if (side < 0 || side > 2) throw std::runtime_error("state of block " + std::to_string(i) + " has an unknown side state");
        b.sides[f] = static_cast<vc::SideState>(side);
      }
      blockAt_[static_cast<std::size_t>(shape_.index(b.cell))] = static_cast<int>(blocks_.size());
      blocks_.push_back(std::move(b));
    }
    messages_.clear();
    s.rng("loss-rng", lossRng_);
    const std::uint64_t m = s.natural("messages");
    for (std::uint64_t i = 0; i < m; ++i) {
      const std::string k = "message" + std::to_string(i) + ".";
      const std::int64_t to = s.integer(k + "to"), from = s.integer(k + "from"), cell = s.integer(k + "cell");
      const auto blocks = static_cast<std::int64_t>(blocks_.size());
      if (to < 0 || to >= blocks || from < -1 || from >= blocks || cell < 0 || cell >= shape_.boxCells())
        throw std::runtime_error("state of message " + std::to_string(i) + " names a block or cell that does not exist");
      messages_.push_back({static_cast<int>(to), static_cast<int>(from), static_cast<int>(cell), s.natural(k + "due")});
    }
  }

 private:
  struct Block {
    vc::Cell cell;
    std::vector<char> known;  // by shape index: filled as far as this block knows
    vc::SideState sides[4] = {};
  };
  struct Message {
    int to, from, cell;
    std::uint64_t due;
  };

  int blockIndex(vc::Cell c) const {
    int i = shape_.index(c);
    return i < 0 ? -1 : blockAt_[static_cast<std::size_t>(i)];
  }

  int add(Block b) {
    updateSides(b);
    int id = static_cast<int>(blocks_.size());
    blockAt_[static_cast<std::size_t>(shape_.index(b.cell))] = id;
    blocks_.push_back(std::move(b));
    return id;
  }

  void send(int to, int from, int cell, std::uint64_t due) {
    if (loss_ > 0 && lossRng_.uniform() < loss_) return;
    // Keep the queue ordered by due frame; equal dues stay in send order.
    auto it = messages_.end();
    while (it != messages_.begin() && std::prev(it)->due > due) --it;
    messages_.insert(it, Message{to, from, cell, due});
  }

  bool known(const Block& b, vc::Cell c) const {
    int i = shape_.index(c);
    return i >= 0 && b.known[static_cast<std::size_t>(i)];
  }

  void updateSides(Block& b) const {
    for (vc::Face f : vc::kFaces) b.sides[static_cast<int>(f)] = sideFor(b, b.cell + vc::offset(f));
  }

  vc::SideState sideFor(const Block& b, vc::Cell c) const {
    if (!shape_.contains(c) || known(b, c)) return vc::SideState::notAttachable;
    // Separation rule along the row and the column through c.
    for (vc::Face t : vc::kFaces) {
      vc::Cell step = vc::offset(t);
      vc::Cell n = c + step;
      if (known(b, n)) continue;  // adjacent: joins, does not separate
      for (; shape_.contains(n); n = n + step)
        if (known(b, n)) return vc::SideState::forbidden;
    }
    return vc::SideState::attachable;
  }

  std::uint64_t latency_;
  double loss_ = 0;
  core::Rng lossRng_{0};
  vc::Shape shape_;
  std::vector<Block> blocks_;
  std::vector<int> blockAt_;  // by shape index
  std::deque<Message> messages_;
};

VES_WORLD_PART("structure", CommunicatingBlocks, "communicating-blocks",
           "Blocks that share the shape and news of attachments with attached neighbours; separation rule.",
           ves::param::integer("hop-latency", 0, "frames a message takes from one block to its neighbour", 0))

}  // namespace ves::plugins::algorithms
