// Views: what a strategy may know, and nothing more. Strategies never see the physics
// engine or the simulation state; the loop builds these from the world each tick.
#pragma once

#include <optional>
#include <vector>

#include "hunt/geometry.h"
#include "hunt/sensing.h"
#include "hunt/world_spec.h"

namespace hunt {

// One normal robot as the team knows it (BCSLA family, greedy, DDR): world frame; its body
// (radius, max_step, ...) as the world gives it.
struct RobotObs : AgentBody {
  int id = 0;
  Pose pose;        // the team's knowledge of the pose (world frame)
  SectorScan scan;  // this robot's own sector readings (its own frame)
  bool sees_evader = false;
  std::vector<int> sees_robots;  // ids of the robots (normal or failed) it sees
};

// Shared team knowledge with a global frame (the BCSLA paper's communication model):
// every normal robot's pose and scan, the evader position as soon as any normal robot
// sees it, and who has failed. Failed robots send nothing, so they are absent from
// `robots` and listed only by id.
struct TeamView {
  int tick = 0;  // the tick being decided (1-based)
  double dt = 1.0;
  std::vector<RobotObs> robots;     // normal robots, in world-file order
  std::vector<int> failed;          // ids of failed robots
  std::optional<Vec2> evader;       // evader centre when some normal robot sees it
  std::vector<int> evader_seen_by;  // ids of the normal robots that see it
  // What is perceived of the evader when seen: heading and velocity over the last tick
  // (per second). Used by the DDR tracker, which needs the evader's current controls.
  double evader_heading = 0.0;
  Vec2 evader_velocity = Vec2::Zero();
  AgentBody evader_body;      // the evader's physics, as known to the team
  double evader_v_max = 0.0;  // its speed bound per second: v_max, or max_step / dt (Step)
};

// What one robot perceives in its own local polar frame Σ_i (pole = its centre, axis =
// its heading) — lilcs. This type holds no world coordinate at all, so a strategy
// that receives only it cannot use a global frame.
struct LocalSeen {
  int id = 0;             // recognised identity (robots); 0 for the evader
  Vec2 p = Vec2::Zero();  // position in Σ_i (cartesian; x along the heading)
  double heading = 0.0;   // its heading relative to this robot's heading
};

// Its own body (radius, max_step, sensing_range, ...) holds no coordinate either.
struct LocalView : AgentBody {
  int tick = 0;
  double dt = 1.0;
  int self = 0;                   // own id (identity, not a position)
  SectorScan scan;                // own sector readings
  std::vector<LocalSeen> robots;  // other robots it sees (normal or failed: it cannot tell)
  std::optional<LocalSeen> evader;
  // Its own motion over the last tick as it believes it executed it (commanded turn and
  // step): what it needs to carry remembered points into the new frame.
  double last_beta = 0.0;
  double last_step = 0.0;
};

// What the evader knows: its own body, pose and scan, and the robots it sees with their bodies
// (world frame; the DDR paper's evader strategies need the pursuer's pose, v_max and b).
struct EvaderView : AgentBody {
  int tick = 0;
  double dt = 1.0;
  Pose pose;
  SectorScan scan;
  struct Seen : AgentBody {
    int id = 0;
    Pose pose;
  };
  std::vector<Seen> robots;
};

}  // namespace hunt
