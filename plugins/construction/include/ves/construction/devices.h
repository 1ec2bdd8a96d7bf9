#pragma once
// The construction world's devices, as its controllers see them: a gripper
// to pick a free block up and attach the one it carries, and a link to the
// blocks it touches (Communicating Blocks: a block answers about its own
// faces; no global map is exposed). Every agent of the world has both
// (labels "gripper" and "link"), bound to that agent alone.
#include "ves/construction/shape.h"
#include "ves/construction/site.h"
#include "ves/core/entity.h"
#include "ves/core/vec2.h"
#include "ves/plugin/actuator.h"
#include "ves/plugin/sensor.h"

namespace ves::construction {

class Gripper : public plugin::Actuator {
 public:
  // Queued for the world, which carries them out in this frame's act
  // (pick-up) and post (attach) phases after checking they are possible.
  virtual void pickUp(core::EntityId block) = 0;
  virtual void attach(core::EntityId neighbour, Face face) = 0;
  virtual core::EntityId carried() const = 0;  // kNoEntity when empty-handed
};

class BlockLink : public plugin::Sensor {
 public:
  virtual bool isFreeBlock(core::EntityId e) const = 0;
  virtual bool isStructure(core::EntityId e) const = 0;  // attached, the seed included
  // What attached block `block` says about one of its faces to this agent
  // (for block kinds that cannot compute, from what the agent has learned).
  virtual SideState side(core::EntityId block, Face face) const = 0;
  virtual bool hasNeighbour(core::EntityId block, Face face) const = 0;
  // Where a block is and half its side, as the block reports them.
  virtual core::Vec2 centre(core::EntityId block) const = 0;
  virtual double halfSize(core::EntityId block) const = 0;
  // This agent touches attached block `block` this frame (its perimeter rays
  // hit it); the structure plugin decides what the agent learns from it.
  virtual void touch(core::EntityId block) = 0;
};

}  // namespace ves::construction
