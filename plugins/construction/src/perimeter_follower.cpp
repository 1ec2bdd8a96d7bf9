#include "ves/construction/perimeter_follower.h"

#include <algorithm>
#include <cmath>

namespace ves::construction {
using core::EntityId;
using core::kNoEntity;
using core::Vec2;

namespace {
Vec2 dirOf(Face f) { return {double(offset(f).x), double(offset(f).y)}; }
}  // namespace

void PerimeterFollower::start(EntityId dockTarget) {
  dockTarget_ = dockTarget;
  hadContact_ = false;
  lost_ = 0;
  asked_ = {kNoEntity, Face::east};
}

// Travel with the structure on face f (on the left); keep a small gap to it.
PerimeterFollower::Step PerimeterFollower::move(Face f, double gap) const {
  Vec2 v = dirOf(clockwise(f)) * s_.speed;
  if (gap >= 0) v += dirOf(f) * std::clamp((gap - 0.02) * 5.0, -0.5, 0.5);
  else v += dirOf(f) * 0.3;  // rounding a corner: drift toward where the structure will be
  return {Outcome::following, v, true};
}

PerimeterFollower::Step PerimeterFollower::step(BlockLink& link, Gripper& gripper, Vec2 pos, double timestep,
                                                std::span<const plugin::RayReading> perimeter) {
  bool contact[4] = {false, false, false, false};
  EntityId touched[4][2] = {{kNoEntity, kNoEntity}, {kNoEntity, kNoEntity}, {kNoEntity, kNoEntity}, {kNoEntity, kNoEntity}};
  double gap[4] = {1e9, 1e9, 1e9, 1e9};
  int slot[4] = {0, 0, 0, 0};
  for (const plugin::RayReading& r : perimeter) {
    if (!r.hit) continue;
    if (!link.isStructure(r.hit.entity)) return {Outcome::obstacle, {}, false};  // another agent or a loose block
    contact[r.group] = true;
    touched[r.group][slot[r.group]++ & 1] = r.hit.entity;
    gap[r.group] = std::min(gap[r.group], r.hit.distance);
  }
  const bool any = contact[0] || contact[1] || contact[2] || contact[3];
  if (!any) {
    if (hadContact_) {
      if (++lost_ > s_.lostFrames) return {Outcome::lost, {}, false};
      // Convex corner: go on a little until clear of the block (the rays
      // start inside the corners), then turn left around it; the structure
      // will be on the face opposite the old direction of travel.
      const int overshoot = static_cast<int>(std::ceil(s_.overshoot / (s_.speed * timestep)));
      if (lost_ <= overshoot) return {Outcome::following, dirOf(clockwise(face_)) * s_.speed, false};
      if (lost_ == overshoot + 1) face_ = opposite(clockwise(face_));
      return move(face_, -1);
    }
    // Docking: go to the nearest open face of the block we were sent to.
    if (dockTarget_ == kNoEntity || !link.isStructure(dockTarget_)) return {Outcome::lost, {}, false};
    if (++lost_ > 4 * s_.lostFrames) return {Outcome::gaveUp, {}, false};
    const Vec2 centre = link.centre(dockTarget_);
    const double half = link.halfSize(dockTarget_);
    Vec2 best{};
    double bestD = 1e18;
    for (Face f : kFaces) {
      if (link.hasNeighbour(dockTarget_, f)) continue;
      Vec2 p = centre + dirOf(f) * (2 * half);
      double d = (p - pos).lengthSquared();
      if (d < bestD) bestD = d, best = p;
    }
    if (bestD == 1e18) return {Outcome::gaveUp, {}, false};
    return {Outcome::following, (best - pos).normalized() * s_.speed, false};
  }
  hadContact_ = true;
  lost_ = 0;
  for (const auto& pair : touched)
    for (EntityId b : pair)
      if (b != kNoEntity) link.touch(b);
  if (!contact[static_cast<int>(face_)])
    for (Face f : kFaces)
      if (contact[static_cast<int>(f)]) {
        face_ = f;
        break;
      }
  // Concave corner: the way ahead is blocked by structure, so turn right.
  for (int i = 0; i < 3 && contact[static_cast<int>(clockwise(face_))]; ++i) face_ = clockwise(face_);
  const Step out = move(face_, gap[static_cast<int>(face_)]);

  // Lined up with a block on the contact face? Ask it about the face we are beside.
  const Vec2 along = dirOf(clockwise(face_));
  bool aligned = false;
  for (EntityId b : touched[static_cast<int>(face_)]) {
    if (b == kNoEntity) continue;
    if (std::fabs((pos - link.centre(b)).dot(along)) > s_.alignTolerance) continue;
    aligned = true;
    const Face toward = opposite(face_);
    if (asked_.first == b && asked_.second == toward) continue;  // once per pass
    asked_ = {b, toward};
    if (link.side(b, toward) == SideState::attachable) gripper.attach(b, toward);
  }
  if (!aligned) asked_ = {kNoEntity, Face::east};
  return out;
}

void PerimeterFollower::saveState(plugin::PluginState& s) const {
  s.put("follow.dock-target", static_cast<std::uint64_t>(dockTarget_));
  s.put("follow.had-contact", hadContact_);
  s.put("follow.lost", lost_);
  s.put("follow.face", static_cast<int>(face_));
  s.put("follow.asked", static_cast<std::uint64_t>(asked_.first));
  s.put("follow.asked-face", static_cast<int>(asked_.second));
}

void PerimeterFollower::loadState(const plugin::PluginState& s) {
  dockTarget_ = s.entity("follow.dock-target");
  hadContact_ = s.boolean("follow.had-contact");
  lost_ = static_cast<int>(s.integer("follow.lost"));
  const std::int64_t face = s.integer("follow.face"), askedFace = s.integer("follow.asked-face");
  if (face < 0 || face > 3 || askedFace < 0 || askedFace > 3) throw std::runtime_error("state value 'follow.face' is not a face");
  face_ = static_cast<Face>(face);
  asked_ = {s.entity("follow.asked"), static_cast<Face>(askedFace)};
}

}  // namespace ves::construction
