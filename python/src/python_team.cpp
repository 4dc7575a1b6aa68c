#include "python/src/python_team.h"

#include "python/src/decisions.h"
#include "python/src/strategy_copy.h"
#include "python/src/views.h"

namespace py = pybind11;

namespace hunt::python {

PythonTeam::PythonTeam(py::object strategy, std::string who, std::string state, py::object world)
    : PythonTeamBase(std::move(strategy), std::move(who), std::move(state)),
      world_(std::move(world)) {
  if (!py::hasattr(object_.get(), "decide"))
    throw py::type_error(who_ + ": a team strategy needs a decide(view) method");
}

TeamDecision PythonTeam::decide(const TeamView& view, RngStreams& rng) {
  py::gil_scoped_acquire gil;
  PyTeamView* v = nullptr;
  const py::object pv = team_view(view, rng, world_.get(), &v);
  const StreamsOpen<PyTeamView> open{v};
  const py::object out = object_.get().attr("decide")(pv);
  return team_decision(out, view, {who_, state_, hooks_.extra_columns.size()});
}

std::optional<SummaryBlock> PythonTeam::summary_block() const {
  py::gil_scoped_acquire gil;
  if (!py::hasattr(object_.get(), "summary_block")) return std::nullopt;
  return summary_block_from(object_.get().attr("summary_block")(), who_);
}

std::unique_ptr<Team> PythonTeam::clone() const {
  py::gil_scoped_acquire gil;
  auto copy = std::make_unique<PythonTeam>(*this);
  copy->object_ = PyRef(copy_strategy_object(object_.get(), who_));
  return copy;
}

}  // namespace hunt::python
