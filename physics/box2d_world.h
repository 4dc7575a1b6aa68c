// hunt::Physics on Box2D 2.4 (float) with the agents' state in double. No Box2D type
// appears here (pimpl), so only physics/*.cpp include Box2D.
//
// Conventions:
// - Agents: robots in spec.robots order, then the evader (index spec.robots.size()).
// - Walls (when spec.bounds is set): four static boxes outside the rectangle, inner faces on
//   the bounds; ids 0 = bottom (y = ymin), 1 = right (x = xmax), 2 = top (y = ymax),
//   3 = left (x = xmin).
// - State: every agent's position is kept in double and integrated exactly from its
//   commanded velocity (the papers' agents are kinematic). Box2D's bodies are placed there
//   each tick and serve the broad phase and contacts; only an agent that Box2D had to push
//   (a touching contact, or its 2-unit-per-step clamp) takes Box2D's float position.
// - Readings, `sensor: {model: exact}` (the default; bcsla §4.6): for each 40° sector the
//   exact distance from the agent's centre to the nearest surface point of another agent, an
//   obstacle or a wall inside the sector and within range, in double
//   (physics/sector_geometry.h). Candidates come from one AABB query over the sensing disc.
//   `sensor: {model: rays, rays: K}`: the nearest hit of K Box2D rays per sector (never
//   closer than the exact reading; a circle hit is redone in double along the ray). The rays
//   walk the leaves of one query of Box2D's tree per scan, with b2World::RayCast's own tests
//   in its order, so each finds what b2World::RayCast finds.
// - Broad phase (exact readings, sight, clearance): a uniform grid over the double positions
//   (physics/uniform_grid.h), placed anew once per step; it yields the bodies whose own box
//   meets a query, which is what Box2D's tree yields less the bodies that only its fattened
//   boxes reach, so every result is the one the tree gives (set_broad_phase picks the tree).
//   Polygons are seen themselves, not their 0.01 contact skin.
// - Sight: `to` within range (centre distance) and no obstacle or wall meeting the segment
//   between the centres, tested in double on the same query's candidates.
// - Contacts (Box2D 2.4, dt = 1, no bullets): resting or pushing contacts settle at about
//   −0.005 between circles and +0.005 from a polygon (skin minus slop). Against static bodies
//   time of impact bounds a transient overlap by ~0.016 (3.25 × b2_linearSlop). Two dynamic
//   agents are only resolved from the next step on, so in the step they meet they can
//   overlap by up to their closing displacement (≤ 0.2 at 0.1 per tick each); the overlap is
//   pushed out over the following steps.
//
// Const queries (scan, sense, sees, min_clearance, position) keep only thread-local scratch,
// so they may run concurrently on one world while nothing mutates it.
//
// Snapshots: Box2D cannot copy a world, and what its next step computes depends on more
// than the bodies' positions (contact impulses, the broad-phase tree), so the world keeps
// the spec it was built from and a log of every mutating call (physics/mutation_log.h; a
// velocity set to zero on a body already at rest is left out, as it changes nothing). A
// snapshot is both; restore() builds the world again from that spec and replays the log,
// which costs about as much as the original steps did.
#pragma once

#include <array>
#include <compare>
#include <memory>
#include <vector>

#include "engine/physics.h"
#include "hunt/world_spec.h"

namespace hunt::physics {

// Which broad phase serves the exact readings, sight and clearance: the grid (the default)
// or Box2D's own tree (the reference the grid is tested against).
enum class BroadPhase { Grid, Box2dTree };

// A body a broad-phase query yields: its kind and its index (agent, obstacle, wall id).
struct NearBody {
  enum class Kind { Agent, Obstacle, Wall };
  Kind kind;
  int index;
  friend bool operator==(const NearBody&, const NearBody&) = default;
  friend auto operator<=>(const NearBody&, const NearBody&) = default;
};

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
  void sense(int agent, double heading, bool only_evader, SectorScan& scan,
             std::vector<int>& visible) const override;
  bool sees(int from, int to) const override;
  // Ignored for a frozen agent.
  void set_velocity(int agent, const Vec2& v) override;
  void teleport(int agent, const Vec2& p) override;
  // Contacts the frozen robot is in are re-created (and counted as begun) on the next step.
  void freeze(int agent) override;
  // One Box2D step (8 velocity, 3 position iterations); free agents then move exactly in
  // double (see State above), and every agent's velocity is zeroed.
  void step(double dt) override;
  int contacts_begun_last_step() const override;
  // Pairs are looked for within each agent's sensing range. Exact in double: circle–circle
  // analytically, circle–polygon as the signed distance of the centre to the polygon itself
  // (not its skin) minus the radius, so an overlap reads minus its penetration depth.
  double min_clearance() const override;
  double min_clearance_below(double bound) const override;
  // Throws std::logic_error after disable_snapshots().
  std::shared_ptr<const PhysicsSnapshot> snapshot() const override;
  // Rebuilds from the snapshot's spec and replays its calls. Throws std::invalid_argument
  // for a snapshot that is not a Box2dWorld's or has another number of agents.
  void restore(const PhysicsSnapshot& s) override;
  // Drops the call log and keeps none from now on: for a run nobody will snapshot (a batch's
  // episode), which saves its memory and the time to write it (a fifth of a tick in a small
  // world).
  void disable_snapshots();

  void set_broad_phase(BroadPhase b);
  // The bodies a query square of half-width `half` about c yields (sorted), except agent
  // `self` (−1: none), with the given broad phase: for tests.
  std::vector<NearBody> bodies_near(const Vec2& c, double half, int self, BroadPhase b) const;
  // The box in double of a body's own shape (an agent's disc, an obstacle, a wall's inner
  // rectangle as the sensor sees it): for tests.
  std::array<double, 4> body_box(const NearBody& body) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hunt::physics
