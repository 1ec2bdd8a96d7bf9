#pragma once
// The robot's-eye renderer (ves::render::EyeView in libves_render), opened
// with dlopen the first time a camera is made: modules are loaded by every
// ves-unit, and a run without a camera must not load OpenSceneGraph/OSMesa.
#include <memory>
#include <string>
#include <vector>

#include "ves/core/world.h"
#include "ves/render/eye_view.h"

namespace ves::plugins::camera {

class Eye {
 public:
  // Throws std::runtime_error naming the library or the reason.
  Eye(int width, int height, double fovDegrees, double range);
  ~Eye();
  Eye(const Eye&) = delete;
  Eye& operator=(const Eye&) = delete;
  // Entity at each pixel (kNoEntity: nothing), width * height, bottom row first.
  const core::EntityId* look(const core::World& world, const render::EyePose& pose, core::EntityId self);

 private:
  void* view_ = nullptr;  // shared with cameras of the same size, field of view and range
  std::vector<core::EntityId> pixels_;
};

}  // namespace ves::plugins::camera
