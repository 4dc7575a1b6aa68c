// A world state as a picture: obstacles, walls, robots (id label, heading tick, colour by
// state), failed robots greyed, the evader, trails, and debug overlays switched per option,
// with a header (world name, step counter, outcome on the last frame) and a legend.
//
// SceneFrame holds everything one frame needs, in world coordinates, so it can be filled from
// a live Simulation (apps/frames_recorder) or from a saved trace.csv (apps/trace_reader): the
// scene never sees a Simulation.
//
// Colours: robots are filled by their state name from a fixed palette (state_color): search
// blue, pursue orange, surround green, catch purple, predict brown, idle cyan, start grey-blue;
// other names get a stable colour from a second palette by a hash of the name. Failed robots
// are light grey, the evader is red (#e41a1c, a colour no state uses).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hunt/decision.h"
#include "hunt/sensing.h"
#include "hunt/world_spec.h"
#include "recording/scene_frame.h"
#include "render/draw_list.h"

namespace hunt::render {

struct Overlays {
  bool sensors = false;  // the nine sector wedges of every agent, cut at their readings
  bool ideal = false;    // each robot's ideal position and a dashed line to it
  bool circles = false;  // the strategy's circles and lines (besieging r_s, catch r_c, ...)
  bool leader = false;   // a ring around the leader
  bool fan = false;      // the evader's feasible candidate directions
  bool trails = false;   // every agent's path so far
  bool rod = false;      // differential-drive robots: the rod to the evader, heading, axle
  bool operator==(const Overlays&) const = default;
};

// "sensors,ideal,circles,leader,fan,trails,rod", "all" or "none" (empty = none). Throws
// std::invalid_argument naming an unknown overlay (with the valid names).
Overlays parse_overlays(const std::string& list);
std::string overlay_names();  // "sensors,ideal,circles,leader,fan,trails,rod"

// The frame model lives with the recordings it is read from (recording/scene_frame.h).
using hunt::SceneAgent;
using hunt::SceneFrame;

// A SceneFrame's agents from a spec, at their initial poses (a starting point for builders
// and tests).
SceneFrame initial_frame(const WorldSpec& spec);

// Every agent's path so far (all points; the scene decimates to its pixel scale).
class Trails {
 public:
  void add(const SceneFrame& f);
  const std::vector<std::vector<Vec2>>& paths() const { return paths_; }
  void clear() { paths_.clear(); }

 private:
  std::vector<std::vector<Vec2>> paths_;  // indexed like SceneFrame::agents
};

struct SceneOptions {
  int width = 800, height = 800;
  Overlays overlays;
  bool header = true;
  bool legend = true;
  bool grid = true;
  std::string title;           // default: the world's name
  std::optional<Bounds> view;  // world rectangle to show (default: see scene_view)
};

// The world-to-pixel mapping a scene uses. Default world rectangle: the bounds (plus a
// margin) when the world has them; otherwise a fixed-size box around the agents' initial poses
// (the sensing range clamped to 2..6, plus 2, on every side; at least 10 × 10), moved to centre
// on the agents only when one of them leaves it. A function of the spec and the frame only, so
// live and replayed frames agree.
View scene_view(const WorldSpec& spec, const SceneFrame& frame, const SceneOptions& opt);

DrawList draw_scene(const WorldSpec& spec, const SceneFrame& frame, const SceneOptions& opt,
                    const Trails* trails = nullptr);

Color state_color(const std::string& state);
extern const Color kEvaderColor;
extern const Color kFailedColor;
extern const Color kObstacleColor;

}  // namespace hunt::render
