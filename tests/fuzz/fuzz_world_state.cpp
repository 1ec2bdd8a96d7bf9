// A checkpoint's kernel bytes (World::loadState: entities, grid lists, events,
// Bullet's state) into a small world of boxes, which then steps on: a
// damaged or crafted state may be refused (std::runtime_error), never crash.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "small_world.h"
#include "ves/core/world.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto w = ves::fuzz::smallWorld();
  try {
    w->loadState(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const std::runtime_error&) {
    return 0;
  }
  for (int f = 0; f < 5; ++f) w->step();
  return 0;
}
