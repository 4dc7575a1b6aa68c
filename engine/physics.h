// What the simulation loop needs of a physics engine. physics/ implements it with Box2D
// (the only place that includes Box2D). Agents are addressed by index: robots in
// world-file order, then the evader last.
#pragma once

#include <memory>
#include <vector>

#include "hunt/geometry.h"
#include "hunt/sensing.h"

namespace hunt {

// Everything of a physics world that evolves (bodies, velocities, frozen agents, contact
// bookkeeping), as one engine keeps it; only that engine reads it.
class PhysicsSnapshot {
 public:
  virtual ~PhysicsSnapshot() = default;
};

class Physics {
 public:
  virtual ~Physics() = default;
  // The world as it is now, to put back with restore(). Immutable, so one snapshot may be
  // restored any number of times, into this world or another built from the same spec.
  virtual std::shared_ptr<const PhysicsSnapshot> snapshot() const = 0;
  // Puts the world back exactly as it was at snapshot(): later steps compute what they
  // computed then. Throws std::invalid_argument for another engine's snapshot or one of a
  // world with another number of agents.
  virtual void restore(const PhysicsSnapshot& s) = 0;
  virtual int agent_count() const = 0;
  // Where the agent is, in double: its commanded motion integrated exactly, unless a
  // contact made the engine move it otherwise during the last step.
  virtual Vec2 position(int agent) const = 0;
  // Sector readings of `agent` for a given heading (the heading lives in SimState).
  virtual SectorScan scan(int agent, double heading) const = 0;
  // One tick's perception of `agent`: its sector readings and the agents it sees (indices,
  // ascending; see sees()). With `only_evader` just the evader (the last agent) is tested
  // for sight, which is all a global-frame team needs of its robots. One broad-phase query
  // serves both, so the cost follows what is within range, not the number of agents.
  virtual void sense(int agent, double heading, bool only_evader, SectorScan& scan,
                     std::vector<int>& visible) const = 0;
  // Range and line of sight: `to` within `from`'s sensing range (centre distance) and no
  // static obstacle or wall on the segment between the centres.
  virtual bool sees(int from, int to) const = 0;
  // The velocity (length per second) the agent will have during the next step.
  virtual void set_velocity(int agent, const Vec2& v) = 0;
  // Moves an agent instantly (scripted teleport, or placing a body from saved state).
  // Contacts are resolved by the next step.
  virtual void teleport(int agent, const Vec2& p) = 0;
  // A failed robot stops for good and becomes a static obstacle.
  virtual void freeze(int agent) = 0;
  virtual void step(double dt) = 0;
  // Contacts that began during the last step (agent–agent and agent–obstacle/wall).
  virtual int contacts_begun_last_step() const = 0;
  // Smallest surface-to-surface gap between any agent and any other body, now
  // (negative: overlap). +infinity when nothing is within the query margin.
  virtual double min_clearance() const = 0;
  // The same, but only gaps smaller than `bound` matter (+infinity when none is): the loop
  // tracks a running minimum, so it only has to look as far as the smallest gap so far.
  virtual double min_clearance_below(double bound) const = 0;
};

}  // namespace hunt
