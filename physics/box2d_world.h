// hunt::Physics on Box2D 2.4 (float). Box2D only moves agent centres; headings live in the
// simulation state. No Box2D type appears here (pimpl), so only physics/*.cpp include Box2D.
//
// Conventions:
// - Agents: robots in spec.robots order, then the evader (index spec.robots.size()).
// - Walls (when spec.bounds is set): four static boxes outside the rectangle, inner faces on
//   the bounds; ids 0 = bottom (y = ymin), 1 = right (x = xmax), 2 = top (y = ymax),
//   3 = left (x = xmin).
// - Readings (bcsla.md A7): centre of the sensing agent to the nearest surface point hit by
//   any of the sector's K rays (so never closer than the exact sector minimum). Box2D finds
//   the hit; a circle's distance is then recomputed in double along the exact ray (Box2D's
//   float circle test is off by up to ~1e-4 near grazing). Rays see polygons themselves, not
//   their 0.01 contact skin. Error against double geometry on the same (float) positions:
//   <= ~1e-6 at range 3. A body containing the sensing agent's centre is not seen.
// - Contacts (Box2D 2.4, dt = 1, no bullets): resting or pushing contacts settle at about
//   −0.005 between circles and +0.005 from a polygon (skin minus slop). Against static bodies
//   time of impact bounds a transient overlap by ~0.016 (3.25 × b2_linearSlop). Two dynamic
//   agents are only resolved from the next step on, so in the step they meet they can
//   overlap by up to their closing displacement (≤ 0.2 at 0.1 per tick each); the overlap is
//   pushed out over the following steps.
//
// Const queries (scan, sees, min_clearance, position) keep no shared scratch state, so they
// may run concurrently on one world while nothing mutates it.
#pragma once

#include <memory>

#include "core/physics.h"
#include "core/world_spec.h"

namespace hunt::physics {

class Box2dWorld final : public hunt::Physics {
 public:
  // Throws std::invalid_argument for shapes Box2D cannot represent (a polygon with < 3 or
  // > 8 points, not convex and counter-clockwise, or without area; a box or circle without
  // positive size; an agent without positive radius; empty bounds) and rays_per_sector < 1.
  // Agent indices out of range throw std::out_of_range in every method.
  explicit Box2dWorld(const WorldSpec& spec);
  ~Box2dWorld() override;
  Box2dWorld(const Box2dWorld&) = delete;
  Box2dWorld& operator=(const Box2dWorld&) = delete;
  Box2dWorld(Box2dWorld&&) noexcept;  // the Box2D world stays where it is (pimpl)
  Box2dWorld& operator=(Box2dWorld&&) noexcept;

  int agent_count() const override;
  Vec2 position(int agent) const override;
  SectorScan scan(int agent, double heading) const override;
  bool sees(int from, int to) const override;
  // Ignored for a frozen agent.
  void set_velocity(int agent, const Vec2& v) override;
  void teleport(int agent, const Vec2& p) override;
  // Contacts the frozen robot is in are re-created (and counted as begun) on the next step.
  void freeze(int agent) override;
  // One Box2D step (8 velocity, 3 position iterations), then every agent's velocity is zeroed.
  // Box2D clamps a body's motion to 2 length units per step.
  void step(double dt) override;
  int contacts_begun_last_step() const override;
  // Pairs are looked for within each agent's sensing range. Exact in double on Box2D's float
  // state: circle–circle analytically, circle–polygon as the signed distance of the centre to
  // the polygon itself (not its skin) minus the radius, so an overlap reads minus its
  // penetration depth for every shape.
  double min_clearance() const override;
  double min_clearance_below(double bound) const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hunt::physics
