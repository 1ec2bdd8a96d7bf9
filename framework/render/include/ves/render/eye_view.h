#pragma once
// A robot's-eye view for camera sensors: the world's entities drawn from a
// point, off-screen with OSMesa, each in a flat colour that names it, so a
// sensor can find which things fill which pixels (colour blobs) with real
// occlusion, field of view and resolution. Plugins reach it through the C
// entry points below (eye_view_entry.cpp), opened with dlopen on first use,
// so that a run without a camera never loads OpenSceneGraph or OSMesa.
#include <cstdint>
#include <memory>
#include <vector>

#include "ves/core/world.h"

namespace ves::render {

struct EyePose {
  double x = 0, y = 0, z = 0.5;  // world units
  double yaw = 0;                // rad, counter-clockwise from +x
  double pitch = 0;              // rad, negative looks down
};

class EyeView {
 public:
  EyeView(int width, int height, double horizontalFovDegrees, double range);
  ~EyeView();
  EyeView(const EyeView&) = delete;
  EyeView& operator=(const EyeView&) = delete;

  // Entity shown at each pixel (row 0 at the bottom), core::kNoEntity where
  // nothing is; `self` is left out (the camera sits inside it). Valid until
  // the next call.
  const std::vector<core::EntityId>& render(const core::World& world, const EyePose& pose, core::EntityId self);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ves::render

// C entry points for dlopen (names resolved with dlsym).
extern "C" {
// Returns null and fills `error` (if given) when the view cannot be made.
void* ves_eye_view_create(int width, int height, double horizontalFovDegrees, double range, char* error, int errorSize);
const ves::core::EntityId* ves_eye_view_render(void* view, const ves::core::World* world, const ves::render::EyePose* pose,
                                                ves::core::EntityId self);
void ves_eye_view_destroy(void* view);
}
