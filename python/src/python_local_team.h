// A team written in Python without communication or global frame (as LILCS is): an object with
// make_controller(robot_id) that returns one controller per robot, each an object with
// decide(local_view). A controller sees only its hunt.LocalView (its own frame; no world
// coordinate) and returns a hunt.RobotDecision whose target and ideal point are in that
// frame. The team object answers hunt::Team's questions (python/src/team_hooks.h; its
// summary_block(controllers) gets {robot id: controller}); what evolves lives in the
// controllers, each copied by its own snapshot()/restore() or deepcopy for snapshots.
#pragma once

#include <pybind11/pybind11.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hunt/strategy.h"
#include "hunt/world_spec.h"
#include "python/src/py_ref.h"
#include "python/src/team_hooks.h"

namespace hunt::python {

class PythonController final : public RobotController {
 public:
  PythonController(pybind11::object controller, std::string who, std::string state,
                   Kinematics kinematics, size_t extra_columns);
  AgentDecision decide(const LocalView& view, Rng& rng) override;
  std::unique_ptr<RobotController> clone() const override;
  const pybind11::object& object() const { return controller_.get(); }

 private:
  PyRef controller_;
  std::string who_, state_;
  Kinematics kinematics_;
  size_t extra_columns_;
};

class PythonLocalTeam final : public PythonTeamBase<LocalTeam> {
 public:
  // With the GIL held. `spec`: the episode's world (each robot's kinematics).
  PythonLocalTeam(pybind11::object team, std::string who, std::string state, const WorldSpec& spec);
  std::unique_ptr<RobotController> make_controller(int robot_id) const override;
  std::optional<SummaryBlock> summary_block() const override;
  // The team object is shared (what evolves lives in the controllers, which LocalTeam's copy
  // clones one by one).
  std::unique_ptr<Team> clone() const override;

 private:
  std::map<int, Kinematics> kinematics_;
};

}  // namespace hunt::python
