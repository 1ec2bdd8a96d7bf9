// Three of Werfel, Bar-Yam, Rus & Nagpal's four block kinds (the fourth is
// communicating-blocks): the same robots and rule, differing only in what a
// robot can learn from a block (learning_structure.h).
#include "learning_structure.h"
#include "ves/plugin/register.h"

namespace ves::plugins::algorithms {

namespace {
int forget(const plugin::Params& p) { return static_cast<int>(p.integer("forget-frames")); }
}  // namespace

class InertBlocks final : public LearningStructure {
 public:
  explicit InertBlocks(const plugin::Params& p) : LearningStructure({false, false}, forget(p)) {}
};
class LabelledBlocks final : public LearningStructure {
 public:
  explicit LabelledBlocks(const plugin::Params& p) : LearningStructure({true, false}, forget(p)) {}
};
class RelabelableBlocks final : public LearningStructure {
 public:
  explicit RelabelableBlocks(const plugin::Params& p) : LearningStructure({true, true}, forget(p)) {}
};

#define VES_FORGET_PARAM \
  ves::param::integer("forget-frames", 45, "frames without touching the structure after which a robot's tour ends and it forgets what it learned", 1)

VES_WORLD_PART("structure", InertBlocks, "inert",
           "Inert blocks: only the seed is distinguishable; a robot learns where it is by reaching the seed and "
           "counting its way along the perimeter, and attaches only where what it saw on that tour proves the "
           "separation rule holds (share/doc/block-kinds.md).",
           VES_FORGET_PARAM)
VES_WORLD_PART("structure", LabelledBlocks, "labelled",
           "Labelled blocks: each block is written its coordinates when it attaches; a robot touching any block knows "
           "where it is, but learns the structure only by touring it (share/doc/block-kinds.md).",
           VES_FORGET_PARAM)
VES_WORLD_PART("structure", RelabelableBlocks, "relabelable",
           "Relabelable blocks: labelled, and each block keeps a record that robots read and rewrite (the filled cells "
           "its visitors knew of), so what one robot learned is left in the structure for the next "
           "(share/doc/block-kinds.md).",
           VES_FORGET_PARAM)

}  // namespace ves::plugins::algorithms
