// What a Python strategy sees of one tick, as numpy arrays (docs/python.md "What a strategy
// sees"): hunt.TeamView (the shared world-frame view of include/hunt/observation.h's TeamView),
// hunt.LocalView (one robot's own frame: no world coordinate, as LocalView) and
// hunt.EvaderView. Each also draws from the agent's own random stream while its decide()
// runs (view.random(), view.normal()), so a Python strategy's randomness is a function of the
// world and seed like a built-in's.
#pragma once

#include <pybind11/pybind11.h>

#include "hunt/observation.h"
#include "hunt/rng.h"
#include "hunt/strategy.h"

namespace hunt::python {

struct PyTeamView {
  int tick = 0;
  double dt = 1.0;
  pybind11::object ids, positions, headings;    // n, n×2, n (normal robots, file order)
  pybind11::object scans, scan_what, scan_ids;  // n×9 each
  pybind11::object sees_evader, sees_robots;    // n bools; n lists of ids
  pybind11::object radius, max_step, sensing_range, v_max, b, kinematics;  // per robot
  pybind11::object failed;                                                 // ids of failed robots
  pybind11::object evader, evader_velocity;  // (x, y) / (vx, vy), or None when unseen
  pybind11::object evader_seen_by;
  double evader_heading = 0.0, evader_radius = 0.2, evader_v_max = 0.0;
  pybind11::object world;     // the episode's hunt.World (bounds, obstacles: the static geometry)
  RngStreams* rng = nullptr;  // set while decide() runs
};

struct PyLocalView {
  int tick = 0;
  double dt = 1.0;
  int self = 0;
  pybind11::object scan, scan_what, scan_ids;                   // 9 each
  pybind11::object robot_ids, robot_positions, robot_headings;  // the robots it sees, own frame
  pybind11::object evader;                                      // (x, y) in its frame, or None
  double evader_heading = 0.0;
  double radius = 0.2, max_step = 0.1, sensing_range = 3.0, last_beta = 0.0, last_step = 0.0;
  Rng* rng = nullptr;  // set while decide() runs
};

struct PyEvaderView {
  int tick = 0;
  double dt = 1.0;
  pybind11::object position;  // (x, y), world frame
  double heading = 0.0;
  pybind11::object scan, scan_what, scan_ids;
  double radius = 0.2, max_step = 0.1, sensing_range = 3.0, v_max = 0.0;
  std::string kinematics;
  pybind11::object robot_ids, robot_positions, robot_headings, robot_radius, robot_v_max, robot_b,
      robot_kinematics;
  pybind11::object world;
  Rng* rng = nullptr;
};

// The views as Python objects (with the GIL held). The returned object owns the struct;
// `out` points into it, so the caller can clear its random stream once decide() returns.
pybind11::object team_view(const TeamView& v, RngStreams& rng, const pybind11::object& world,
                           PyTeamView** out);
pybind11::object local_view(const LocalView& v, Rng& rng, PyLocalView** out);
// `rng` null: a view to judge capture by (EvaderStrategy::captured), which draws nothing.
pybind11::object evader_view(const EvaderView& v, Rng* rng, const pybind11::object& world,
                             PyEvaderView** out);

// Closes a view's random streams when the decide() call it was made for returns, however it
// returns (the streams are the loop's, gone after the call).
template <class View>
struct StreamsOpen {
  View* view;
  ~StreamsOpen() { view->rng = nullptr; }
};

void bind_views(pybind11::module_& m);

}  // namespace hunt::python
