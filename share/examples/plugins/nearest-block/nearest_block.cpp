// A sensor that knows where the nearest free block is, within a radius,
// whatever stands in between: an idealised beacon, to compare against the
// thesis's sweeping colour detector. Any controller that reads a detector
// (the builder's "block" sensor) can use it unchanged.
#include <ves/plugin/register.h>

namespace ves::plugins::example {

class NearestBlock final : public plugin::DetectorSensor {
 public:
  explicit NearestBlock(const plugin::Params& p) : radius_(p.real("radius")), height_(p.real("height")) {}

  void sense(const plugin::SenseContext& ctx) override {
    const core::World& w = ctx.world;
    const core::Vec2 me = ctx.agent.position(w);
    found_.reset();
    // Neighbour query on the world's grid: only cells within the radius.
    w.grid().forEachInBox(me.x - radius_, me.y - radius_, me.x + radius_, me.y + radius_, [&](core::EntityId id) {
      const core::Entity& e = w.entities()[id];
      // Free blocks are white and stand on the floor (carried ones ride higher).
      if (!e.colour.near(core::Colour{1, 1, 1, 1}, 0.05f) || height_ < e.box.z0 || height_ > e.box.z1) return;
      const core::Vec2 p{e.box.x, e.box.y};
      const double d = (p - me).length();
      if (d <= radius_ && (!found_ || d < found_->distance || (d == found_->distance && id < found_->entity)))
        found_ = plugin::Detection{id, p, d};
    });
  }

  std::optional<plugin::Detection> detection() const override { return found_; }
  void forget(std::uint64_t) override { found_.reset(); }

 private:
  double radius_, height_;
  std::optional<plugin::Detection> found_;
};

VES_PLUGIN(sensor, NearestBlock, "nearest-block", "The nearest free block within a radius, seen through anything.",
           ves::param::real("radius", 70, "ft", "how far the sensor reaches", 0.0),
           ves::param::real("height", 0.5, "ft", "height at which blocks are looked for", 0.0))

}  // namespace ves::plugins::example
