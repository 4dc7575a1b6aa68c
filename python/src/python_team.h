// A team strategy written in Python: any object with `decide(view)`. Each tick the team's
// view is handed to it as a `hunt.TeamView` (ids, positions n×2, headings, evader (x, y) or
// None, step); it returns an n×2 array of ideal positions in the world frame, one row per
// robot of the view, which the engine moves to through direction optimization exactly as it
// does for the C++ strategies. A row with a NaN makes that robot stay.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hunt/strategy.h"

namespace hunt::python {

// What a Python strategy sees of one tick (hunt.TeamView).
struct PyTeamView {
  pybind11::object ids, positions, headings, evader;
  int step = 0;
};

class PythonTeam final : public TeamStrategy {
 public:
  // `state`: the state name its robots carry in the trace and in Simulation.states().
  PythonTeam(pybind11::object strategy, std::string state);
  // Holds the GIL to drop the object: a batch destroys its episodes on worker threads.
  ~PythonTeam() override;
  // Called with or without the GIL (a batch's worker threads): it takes it while Python runs.
  TeamDecision decide(const TeamView& view, RngStreams& rng) override;

 private:
  std::unique_ptr<pybind11::object> strategy_;
  std::string state_;
};

void bind_python_team(pybind11::module_& m);

}  // namespace hunt::python
