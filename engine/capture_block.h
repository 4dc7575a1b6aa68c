// "Who makes the capture": summary.json's `capture` block, written for every episode of a
// hunting world (one whose team strategy ends with capture; not the DDR paper's goal-seeking
// team), whether or not the world names a narrative. The facts are of the capture step —
// the episode's final state when the evader is captured — and are computed once, when the
// episode is finished (Episode::result), from run_log's geometry (capture_geometry), so
// the narrative block's capture facts (engine/narratives.h) are the same numbers.
//
//   robot_min_distance, robot_max_distance, robot_mean_distance
//       centre to centre, robot to evader, over the robots not failed at the capture (a
//       stopped robot does not capture); null when every robot has failed
//   evader_wall_clearance, evader_obstacle_clearance
//       surface gaps from the evader to the nearest wall / obstacle (CaptureGeometry); null
//       when the world has no walls / no obstacles
//   evader_blocked_by_walls
//       how many of the evader's nine sectors read a wall or an obstacle (not a robot, and
//       not nothing) at the capture: its own sensor at its heading, as the capture test saw
//       it; a failed robot still reads as a robot
//
// Every fact is null when the evader is not captured.
#pragma once

#include <optional>
#include <vector>

#include "engine/run_log.h"
#include "engine/physics.h"
#include "hunt/sensing.h"
#include "hunt/sim_state.h"
#include "hunt/strategy.h"
#include "hunt/world_spec.h"

namespace hunt {

struct CaptureFacts {
  std::optional<double> robot_min_distance, robot_max_distance, robot_mean_distance;
  std::optional<double> evader_wall_clearance, evader_obstacle_clearance;
  std::optional<int> evader_blocked_by_walls;
};

// True when `spec`'s team strategy hunts (capture applies: StrategyInfo::capture_applies);
// an unknown strategy counts as hunting, as the simulation does.
bool world_hunts(const WorldSpec& spec);

// The sectors of `scan` whose reading is a wall or an obstacle.
int sectors_blocked_by_walls(const SectorScan& scan);

// The facts of geometry `g`, leaving out of the robot distances every robot i with
// failed[i] (an index past `failed` counts as not failed). `evader_scan` (may be null: the
// fact stays null) is the evader's scan at g's step.
CaptureFacts capture_facts(const CaptureGeometry& g, const std::vector<bool>& failed,
                           const SectorScan* evader_scan);

// The facts of a finished episode: its final state and the physics world it ran in (for the
// evader's scan). All null unless state.outcome is Captured.
CaptureFacts episode_capture_facts(const WorldSpec& spec, const SimState& state,
                                   const Physics& physics);

// The `capture` summary block: every key above, in that order, null where the fact is.
// capture_block(CaptureFacts{}) lists the keys (for checking a sweep's `record:`).
SummaryBlock capture_block(const CaptureFacts& facts);

}  // namespace hunt
