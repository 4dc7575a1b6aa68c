#include "python/src/python_team.h"

#include "python/src/decisions.h"
#include "python/src/strategy_copy.h"
#include "python/src/views.h"

namespace py = pybind11;

namespace hunt::python {

PythonTeam::PythonTeam(py::object strategy, std::string who, std::string state, py::object world)
    : strategy_(std::move(strategy)),
      world_(std::move(world)),
      who_(std::move(who)),
      state_(std::move(state)) {
  if (!py::hasattr(strategy_.get(), "decide"))
    throw py::type_error(who_ + ": a team strategy needs a decide(view) method");
  hooks_ = TeamHooks::of(strategy_.get(), who_);
}

PythonTeam::PythonTeam(const PythonTeam& other, py::object strategy)
    : strategy_(std::move(strategy)),
      world_(other.world_),
      who_(other.who_),
      state_(other.state_),
      hooks_(other.hooks_) {}

TeamDecision PythonTeam::decide(const TeamView& view, RngStreams& rng) {
  py::gil_scoped_acquire gil;
  PyTeamView* v = nullptr;
  const py::object pv = team_view(view, rng, world_.get(), &v);
  struct Close {  // the streams are the loop's: gone once decide() returns, whatever happens
    PyTeamView* v;
    ~Close() { v->rng = nullptr; }
  } close{v};
  const py::object out = strategy_.get().attr("decide")(pv);
  return team_decision(out, view, {who_, state_, hooks_.extra_columns.size()});
}

std::optional<SummaryBlock> PythonTeam::summary_block() const {
  py::gil_scoped_acquire gil;
  if (!py::hasattr(strategy_.get(), "summary_block")) return std::nullopt;
  return summary_block_from(strategy_.get().attr("summary_block")(), who_);
}

Outcome PythonTeam::on_timeout() const { return timeout_outcome_of(strategy_.get(), who_); }

std::unique_ptr<Team> PythonTeam::clone() const {
  py::gil_scoped_acquire gil;
  return std::unique_ptr<Team>(new PythonTeam(*this, copy_strategy_object(strategy_.get(), who_)));
}

}  // namespace hunt::python
