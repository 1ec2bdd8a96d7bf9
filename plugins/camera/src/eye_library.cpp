#include "eye_library.h"

#include <dlfcn.h>

#include <algorithm>
#include <mutex>
#include <stdexcept>

#include "ves/open/install_layout.h"

namespace ves::plugins::camera {
namespace {

struct EyeFunctions {
  decltype(&ves_eye_view_create) create = nullptr;
  decltype(&ves_eye_view_render) render = nullptr;
  decltype(&ves_eye_view_destroy) destroy = nullptr;
  std::string error;
};

// Opened once per process. libOSMesa goes into the global scope first: OSG
// finds GL entry points through it (REFERENCE.md's link-order pitfall).
const EyeFunctions& functions() {
  static const EyeFunctions f = [] {
    EyeFunctions out;
    if (!dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_GLOBAL) && !dlopen("libOSMesa.so", RTLD_NOW | RTLD_GLOBAL)) {
      out.error = std::string("cannot load libOSMesa: ") + dlerror();
      return out;
    }
    const std::string lib = (open::installPrefix() / "lib" / "libves_render.so").string();
    void* h = dlopen(lib.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (!h) {
      out.error = "cannot load " + lib + ": " + dlerror();
      return out;
    }
    out.create = reinterpret_cast<decltype(out.create)>(dlsym(h, "ves_eye_view_create"));
    out.render = reinterpret_cast<decltype(out.render)>(dlsym(h, "ves_eye_view_render"));
    out.destroy = reinterpret_cast<decltype(out.destroy)>(dlsym(h, "ves_eye_view_destroy"));
    if (!out.create || !out.render || !out.destroy) out.error = lib + " has no eye view (an older VES?)";
    return out;
  }();
  return f;
}

// One OSMesa context draws at a time: renders are serialised (they are
// deterministic, so the order agents render in changes nothing), and all
// cameras with the same size and field of view share one view (drawn as far
// as the longest range asked for so far; a sensor leaves out what is beyond
// its own range), so 24 agents' two cameras are one OSG viewer, not 48:
// switching OSMesa contexts between pictures costs more than drawing them.
struct SharedViews {
  std::mutex lock;
  struct Entry {
    int width, height;
    double fov, range;
    void* view;
    int users;
  };
  std::vector<Entry> entries;
};
SharedViews& shared() {
  static SharedViews s;
  return s;
}

}  // namespace

Eye::Eye(int width, int height, double fov, double range) : pixels_(static_cast<std::size_t>(width * height)) {
  const EyeFunctions& f = functions();
  if (!f.error.empty()) throw std::runtime_error(f.error);
  SharedViews& s = shared();
  std::lock_guard<std::mutex> l(s.lock);
  for (auto& e : s.entries)
    if (e.width == width && e.height == height && e.fov == fov && e.range >= range) {
      ++e.users;
      view_ = e.view;
      return;
    }
  char why[256] = "";
  view_ = f.create(width, height, fov, range, why, sizeof why);
  if (!view_) throw std::runtime_error(std::string("cannot make the camera's view: ") + why);
  s.entries.push_back({width, height, fov, range, view_, 1});
}

Eye::~Eye() {
  if (!view_) return;
  SharedViews& s = shared();
  std::lock_guard<std::mutex> l(s.lock);
  for (auto it = s.entries.begin(); it != s.entries.end(); ++it)
    if (it->view == view_ && --it->users == 0) {
      functions().destroy(view_);
      s.entries.erase(it);
      return;
    }
}

const core::EntityId* Eye::look(const core::World& world, const render::EyePose& pose, core::EntityId self) {
  SharedViews& s = shared();
  std::lock_guard<std::mutex> l(s.lock);
  const core::EntityId* ids = functions().render(view_, &world, &pose, self);
  std::copy(ids, ids + pixels_.size(), pixels_.begin());
  return pixels_.data();
}

}  // namespace ves::plugins::camera
