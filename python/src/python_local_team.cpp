#include "python/src/python_local_team.h"

#include "python/src/decisions.h"
#include "python/src/strategy_copy.h"
#include "python/src/views.h"

namespace py = pybind11;

namespace hunt::python {

PythonController::PythonController(py::object controller, std::string who, std::string state,
                                   Kinematics kinematics, size_t extra_columns)
    : controller_(std::move(controller)),
      who_(std::move(who)),
      state_(std::move(state)),
      kinematics_(kinematics),
      extra_columns_(extra_columns) {}

AgentDecision PythonController::decide(const LocalView& view, Rng& rng) {
  py::gil_scoped_acquire gil;
  PyLocalView* v = nullptr;
  const py::object pv = local_view(view, rng, &v);
  const StreamsOpen<PyLocalView> open{v};
  const py::object out = controller_.get().attr("decide")(pv);
  return robot_decision(out, view, kinematics_, {who_, state_, extra_columns_});
}

std::unique_ptr<RobotController> PythonController::clone() const {
  py::gil_scoped_acquire gil;
  return std::make_unique<PythonController>(
      copy_strategy_object(controller_.get(), who_ + "'s controller"), who_, state_, kinematics_,
      extra_columns_);
}

PythonLocalTeam::PythonLocalTeam(py::object team, std::string who, std::string state,
                                 const WorldSpec& spec)
    : PythonTeamBase(std::move(team), std::move(who), std::move(state)) {
  for (const auto& r : spec.robots) kinematics_[r.id] = r.kinematics;
}

std::unique_ptr<RobotController> PythonLocalTeam::make_controller(int robot_id) const {
  py::gil_scoped_acquire gil;
  py::object c = object_.get().attr("make_controller")(robot_id);
  if (!py::hasattr(c, "decide"))
    throw py::type_error(who_ + ": make_controller(" + std::to_string(robot_id) +
                         ") must return an object with decide(local_view)");
  const auto k = kinematics_.find(robot_id);
  return std::make_unique<PythonController>(std::move(c), who_, state_,
                                            k == kinematics_.end() ? Kinematics::Step : k->second,
                                            hooks_.extra_columns.size());
}

std::optional<SummaryBlock> PythonLocalTeam::summary_block() const {
  py::gil_scoped_acquire gil;
  if (!py::hasattr(object_.get(), "summary_block")) return std::nullopt;
  py::dict controllers;
  for (const auto& [id, c] : this->controllers())
    controllers[py::int_(id)] = static_cast<const PythonController*>(c)->object();
  // summary_block(controllers): a local team's facts live in its robots.
  return summary_block_from(object_.get().attr("summary_block")(controllers), who_);
}

std::unique_ptr<Team> PythonLocalTeam::clone() const {
  return std::make_unique<PythonLocalTeam>(*this);
}

}  // namespace hunt::python
