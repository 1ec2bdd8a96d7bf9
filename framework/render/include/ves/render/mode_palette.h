#pragma once
// The colour an agent is drawn in for what it is doing (Agent::mode, the
// modes --trace records): fixed colours for the shipped controllers' modes,
// and for any other plugin's a colour of its own.
#include <cstddef>
#include <map>
#include <string>
#include <string_view>

#include "ves/core/entity.h"

namespace ves::render {

// The colour of a mode on its own: a shipped controller's fixed colour, else
// one picked by the mode's name (two names may then share a colour).
core::Colour modeColour(std::string_view mode);

// The colours of one picture's modes: the shipped modes' fixed ones, and for
// the others the next unused colour of a distinct set, in the order the modes
// first appear, so every mode a scenario uses gets its own (up to the set's
// size; beyond it, modeColour's).
// A mode's colour for an agent of group `group` (from 0): group 0 as it is,
// each later group mixed with a hue of its own, so a picture of several groups
// shows each as a family of colours.
core::Colour groupTint(core::Colour colour, int group);

class ModePalette {
 public:
  core::Colour colour(const std::string& mode);

 private:
  std::map<std::string, core::Colour, std::less<>> assigned_;
  std::size_t next_ = 0;
};

}  // namespace ves::render
