#pragma once
#include <stdexcept>

#include "site.h"
#include "ves/plugin/bind_context.h"
#include "ves/plugin/world_plugin.h"

namespace ves::plugins::foraging {

// The foraging world's services, for a device being bound.
inline Site& siteOf(const plugin::BindContext& ctx) {
  if (auto* site = dynamic_cast<Site*>(&ctx.worldPlugin)) return *site;
  throw std::runtime_error("works only in a foraging world");
}

}  // namespace ves::plugins::foraging
