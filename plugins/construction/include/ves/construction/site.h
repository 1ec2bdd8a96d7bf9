#pragma once
// The construction world as a controller sees it: what a sensed entity is, and
// the two actions an agent can ask for. Questions about attachment go to the
// attached block itself (Communicating Blocks); no global map is exposed.
#include <cstdint>

#include "ves/construction/shape.h"
#include "ves/core/entity.h"
#include "ves/core/vec2.h"

namespace ves::construction {

enum class SideState : int { notAttachable = 0, attachable = 1, forbidden = 2 };
const char* sideStateName(SideState s);

class Site {
 public:
  virtual ~Site();
  virtual bool isFreeBlock(core::EntityId e) const = 0;
  virtual bool isStructure(core::EntityId e) const = 0;  // attached, the seed included
  // Ask attached block `block` about one of its faces.
  virtual SideState side(core::EntityId block, Face face) const = 0;
  // The same question from agent `agent` beside that face: for block kinds
  // that cannot compute, the answer comes from what this agent has learned.
  virtual SideState side(int agent, core::EntityId block, Face face) const = 0;
  // Agent `agent` touches attached block `block` (its perimeter rays hit it)
  // this frame; the structure plugin decides what the agent learns from it.
  virtual void touch(int agent, core::EntityId block) = 0;
  virtual bool hasNeighbour(core::EntityId block, Face face) const = 0;
  virtual core::EntityId carriedBy(int agent) const = 0;  // kNoEntity when empty-handed

  // Queued; carried out by the world in the act (pick-up) and post (attach)
  // phases of this frame, after checking they are possible.
  virtual void requestPickUp(int agent, core::EntityId block) = 0;
  virtual void requestAttach(int agent, core::EntityId neighbour, Face face) = 0;
};

}  // namespace ves::construction
