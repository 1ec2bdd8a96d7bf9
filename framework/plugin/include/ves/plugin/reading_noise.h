#pragma once
// Gaussian noise on a sensor's readings or an actuator's commands, as Stage and Gazebo put on every
// sensor and ARGoS on its proximity sensors: a standard deviation in the
// reading's own unit (a `noise` parameter, 0 by default). Each agent's sensor
// draws from a stream of its own, named by the sensor's label and the agent's
// index, derived from the run's seed: the same seed gives the same readings
// on any thread count, and noise 0 draws nothing, so a run without noise is
// the run it always was.
#include <optional>
#include <string>

#include "ves/core/rng.h"
#include "ves/core/world.h"
#include "ves/plugin/agent.h"
#include "ves/plugin/bind_context.h"
#include "ves/plugin/plugin_state.h"
#include "ves/plugin/sensor.h"

namespace ves::plugin {

class ReadingNoise {
 public:
  explicit ReadingNoise(double sigma) : sigma_(sigma) {}
  bool on() const { return sigma_ > 0; }
  double sigma() const { return sigma_; }

  // In the device's bind(): which sensor or actuator of which agent this is;
  // a device with noise on two readings names the second's `aspect`, for a
  // stream of its own.
  void bind(const BindContext& ctx, std::string_view aspect = {});
  // A draw of N(0, sigma^2); sigma 0 gives 0 and draws nothing. Inline, so a
  // sensor without noise pays one test a reading, not a call.
  double draw(const core::World& world) { return on() ? drawNow(world) : 0.0; }
  // A ray's first hit moved along the ray by the noise, kept within (0, range].
  void perturb(const core::World& world, RayReading& ray) {
    if (on() && ray.hit) perturbNow(world, ray);
  }

  // For the device's checkpoint (only when on()); a second reading's keys
  // are prefixed by its aspect ("heading.noise-rng").
  void saveState(PluginState& s) const;
  void loadState(const PluginState& s);

 private:
  double drawNow(const core::World& world);
  void perturbNow(const core::World& world, RayReading& ray);
  double sigma_;
  std::string purpose_, key_;  // key_: "" or "ASPECT."
  std::uint64_t agent_ = 0;
  std::optional<core::Rng> rng_;  // made at the first draw, from the world's seeds
};

}  // namespace ves::plugin
