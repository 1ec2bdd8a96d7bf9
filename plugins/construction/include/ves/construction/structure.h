#pragma once
// A structure plugin: the block-side algorithm that decides where blocks may
// attach. The world tells it when a block joins; agents' questions reach it
// through the world's Site.
#include <cstdint>

#include "ves/construction/shape.h"
#include "ves/construction/site.h"
#include "ves/plugin/plugin.h"

namespace ves::construction {

class Structure : public plugin::Plugin {
 public:
  // The seed block at (0, 0) is attached and knows the shape.
  virtual void start(const Shape& shape) = 0;
  // A block joined at `cell` this frame (it has an attached neighbour).
  virtual void attached(Cell cell, std::uint64_t frame) = 0;
  // Post phase: carry messages between attached neighbours.
  virtual void deliver(std::uint64_t frame) = 0;
  // The block at `block` answers for its face.
  virtual SideState side(Cell block, Face face) const = 0;
};

}  // namespace ves::construction
