#pragma once
// The block kinds whose blocks cannot compute (Werfel, Bar-Yam, Rus & Nagpal
// 2006): inert, labelled and relabelable. Their robots decide from what they
// have learned on the current tour of the structure, with one rule for all
// three (construction::BuildOrder: a cell needs its neighbours toward the
// roots of its row and column, facts that never go stale); the kinds differ
// only in what a robot can learn from a block it touches:
//   inert:       nothing but "this is the seed"; a robot knows where it is
//                only after reaching the seed, counting its way from there;
//   labelled:    the block's coordinates, written once at attachment;
//   relabelable: the coordinates and a record that robots read and rewrite:
//                the filled cells each visitor knew of, so one robot's tour
//                is left in the structure for the next.
// share/doc/block-kinds.md gives the algorithm and why it cannot break the
// separation rule.
#include <vector>

#include "ves/construction/build_order.h"
#include "ves/construction/structure.h"

namespace ves::plugins::algorithms {

struct BlockAbilities {
  bool labels = false;   // a block tells a touching robot its cell
  bool records = false;  // robots read and rewrite a block's record
};

class LearningStructure : public construction::Structure {
 public:
  LearningStructure(BlockAbilities abilities, int forgetFrames) : can_(abilities), forgetFrames_(forgetFrames) {}

  void start(const construction::StructureStart& start) override;
  void attached(construction::Cell cell, std::uint64_t frame, int agent) override;
  void deliver(std::uint64_t frame) override;
  construction::SideState side(construction::Cell block, construction::Face face) const override;
  void touch(int agent, construction::Cell block, std::uint64_t frame) override;
  construction::SideState side(int agent, construction::Cell block, construction::Face face) const override;

  bool savesState() const override { return true; }
  void saveState(plugin::PluginState& s) const override;
  void loadState(const plugin::PluginState& s) override;

 private:
  // One robot's tour: what it has learned since it last came to the structure.
  struct Tour {
    std::uint64_t last = 0;  // frame of the last touch
    bool touching = false, located = false;
    std::vector<char> known;  // by shape index: seen filled (or read so in a record)
    std::vector<std::pair<construction::Cell, construction::Cell>> read;  // block's true cell -> the cell the robot took it for
    construction::Cell previous;  // the last cell read
    bool hasPrevious = false;
    std::vector<int> writes;  // relabelable: blocks (shape index) to write the tour's knowledge into
    core::Rng misreadRng{0};
  };

  void newTour(Tour& t) const;
  bool known(const std::vector<char>& map, construction::Cell c) const;
  bool filled(construction::Cell c) const { return known(filled_, c); }

  BlockAbilities can_;
  int forgetFrames_;
  double misread_ = 0;
  construction::Shape shape_;
  construction::BuildOrder order_;
  std::vector<char> filled_;                // by shape index: the true structure
  std::vector<std::vector<char>> records_;  // by shape index: relabelable blocks' records
  std::vector<Tour> tours_;                 // by agent
};

}  // namespace ves::plugins::algorithms
