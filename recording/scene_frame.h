// One recorded step as a picture needs it: every agent's pose, state, ideal point and readings,
// and the team's circles and lines, in world coordinates. Filled from a live run
// (render/frames_recorder.h) or from a saved trace.csv (recording/trace_reader.h), so both draw the
// same frame.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hunt/decision.h"
#include "hunt/sensing.h"
#include "hunt/world_spec.h"

namespace hunt {

// An agent as drawn: its body (include/hunt/agent_body.h) at this step's pose.
struct SceneAgent : AgentBody {
  int id = 0;
  bool evader = false;
  Pose pose;
  bool failed = false;
  std::string state;
  std::optional<Vec2> ideal;
  std::optional<SectorScan> scan;  // for the sensors overlay (readings at this pose)
};

struct SceneFrame {
  int step = 0;
  double time = 0.0;
  std::vector<SceneAgent> agents;  // robots in world-file order, then the evader last
  int leader = 0;                  // 0: none
  std::vector<DebugCircle> circles;
  std::vector<DebugLine> lines;
  std::vector<double> evader_directions;  // world-frame angles
  // Set on the last frame of a run (the outcome is decided after the last record).
  std::optional<Outcome> outcome;
};

}  // namespace hunt
