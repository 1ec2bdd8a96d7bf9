#pragma once
// A structure plugin: one kind of block and what robots can learn from it.
// The world tells it when a block joins and which blocks each agent touches;
// agents' questions ("may the face beside me take a block?") reach it through
// the world's Site. Communicating Blocks answers from the blocks' own
// knowledge; the kinds whose blocks cannot compute (inert, labelled,
// relabelable) answer from what that agent has learned, which is why the
// robots' side of the protocol lives here too.
#include <cstdint>

#include "ves/construction/shape.h"
#include "ves/construction/site.h"
#include "ves/core/rng.h"
#include "ves/plugin/plugin.h"

namespace ves::construction {

struct StructureStart {
  const Shape& shape;
  const core::SeedSequence& seeds;  // for the kind's own random streams (faults)
  int agents = 0;
  double messageLoss = 0;  // <faults message-loss>: chance a block-to-block message is lost
  double misread = 0;      // <faults misread>: chance a robot misreads a block's label
};

class Structure : public plugin::Plugin {
 public:
  // The seed block at (0, 0) is attached and knows the shape.
  virtual void start(const StructureStart& start) = 0;
  // `agent` attached a block at `cell` this frame (it has an attached neighbour).
  virtual void attached(Cell cell, std::uint64_t frame, int agent) = 0;
  // Post phase: carry messages between attached neighbours, write what
  // robots left in blocks.
  virtual void deliver(std::uint64_t frame) = 0;
  // Shapes with holes are refused unless the structure orders its cells for them.
  virtual bool acceptsHoles() const { return false; }
  // What the block at `block` would say of its face, as drawn on the data line.
  virtual SideState side(Cell block, Face face) const = 0;

  // Control phase, one agent's own slot (agents run in parallel): `agent`
  // touches the attached block at `block` with its perimeter rays.
  virtual void touch(int agent, Cell block, std::uint64_t frame) { (void)agent, (void)block, (void)frame; }
  // Agent `agent`, beside face `face` of the block at `block`: may it attach there?
  virtual SideState side(int agent, Cell block, Face face) const { (void)agent; return side(block, face); }
};

}  // namespace ves::construction
