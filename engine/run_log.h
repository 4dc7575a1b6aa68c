// What one run did, kept cheaply enough to sit beside every episode of a sweep: each robot's
// states as spans of consecutive steps (not per-tick copies), the step of each failure, the
// outcome, and the geometry at the last recorded step — the capture step when the evader is
// captured, since the loop records a tick before it checks capture. engine/narratives.h judges
// these logs against the papers' narrated sequences.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hunt/geometry.h"
#include "engine/simulation.h"
#include "hunt/world_spec.h"

namespace hunt {

// One stretch of consecutive recorded steps in one state (steps inclusive).
struct LogSpan {
  std::string state;
  int from = 0, to = 0;
};

struct RobotRun {
  int id = 0;
  // From step 0 to the last recorded step. States as trace.csv writes them: "start" at
  // step 0, then the decision's state, "failed" once the robot is dysfunctional, "idle"
  // when the team decided nothing for it.
  std::vector<LogSpan> spans;
  std::optional<int> failed_at;  // the first recorded step at which it is failed
};

// Distances at one recorded step. Clearances are surface gaps: the distance from the
// evader's centre to the nearest point of the wall or obstacle minus the evader's radius
// (negative when they overlap; the centre inside an obstacle counts its depth as negative
// distance).
struct CaptureGeometry {
  int step = 0;
  std::vector<double> robot_distance;        // per robot (spec order), centre to centre
  std::optional<double> wall_clearance;      // nearest of the four walls; none without bounds
  std::optional<double> obstacle_clearance;  // nearest obstacle; none without obstacles
};

struct RunLog {
  std::vector<RobotRun> robots;  // spec order
  int last_step = -1;            // the last recorded step; -1 when nothing was recorded
  Outcome outcome = Outcome::Running;
  std::optional<int> capture_step;
  std::optional<CaptureGeometry> final_geometry;  // at last_step

  // The index of robot `id`, or -1.
  int index_of(int id) const;
  // Robot `robot`'s (index) state at `step`; "" outside the recorded steps.
  const std::string& state(int robot, int step) const;
  // True when robot `robot` (index) is failed at `step`.
  bool failed(int robot, int step) const {
    const auto& f = robots.at(robot).failed_at;
    return f && *f <= step;
  }
};

// Surface gap from a disc (centre p, radius r) to the nearest wall of the arena.
double wall_clearance(const Bounds& b, const Vec2& p, double r);
// Surface gap from a disc to one obstacle (circle; box and polygon through their
// counter-clockwise points).
double obstacle_clearance(const Obstacle& o, const Vec2& p, double r);
// The geometry of the given positions (robots in spec order) in `spec`'s world.
CaptureGeometry capture_geometry(const WorldSpec& spec, int step, const std::vector<Vec2>& robots,
                                 const Vec2& evader);

// Builds a RunLog while the loop runs. The loop sets the outcome only after the last
// record (and a strategy may end the episode before recording, the DDR paper's goal), so the
// caller supplies it to finish() from the episode's result, with the world: the log keeps
// no pointer to the spec it was recorded with (an Episode's own copy ends with it).
class RunLogRecorder final : public Recorder {
 public:
  void record(const WorldSpec& spec, const SimState& state, const TickRecord& tick) override;
  // The log so far, with the outcome and the geometry at the last recorded step in `spec`'s
  // world (the one recorded).
  RunLog finish(const WorldSpec& spec, Outcome outcome, std::optional<int> capture_step) const;

 private:
  RunLog log_;
  std::vector<Vec2> robot_positions_;  // at the last recorded step
  Vec2 evader_position_ = Vec2::Zero();
};

}  // namespace hunt
