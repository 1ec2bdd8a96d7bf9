#pragma once
#include <span>

#include "ves/core/world.h"
#include "ves/plugin/agent.h"
#include "ves/plugin/plugin.h"

namespace ves::plugin {

// Runs at the end of the post phase; reads only.
class Observer : public Plugin {
 public:
  virtual void observe(const core::World& world, std::span<const Agent> agents) = 0;
};

}  // namespace ves::plugin
