#include "python/src/python_evader.h"

#include <algorithm>

#include "python/src/decisions.h"
#include "python/src/strategy_copy.h"
#include "python/src/team_hooks.h"
#include "python/src/views.h"
#include "strategies/safety_motion.h"

namespace py = pybind11;

namespace hunt::python {

PythonEvader::PythonEvader(py::object strategy, std::string who, std::string state,
                           py::object world, const Params& params)
    : strategy_(std::move(strategy)),
      world_(std::move(world)),
      who_(std::move(who)),
      state_(std::move(state)) {
  if (!py::hasattr(strategy_.get(), "decide"))
    throw py::type_error(who_ + ": an evader strategy needs a decide(view) method");
  extra_columns_ = TeamHooks::of(strategy_.get(), who_).extra_columns;
  own_test_ = py::hasattr(strategy_.get(), "captured");
  const SafetyParams p = SafetyParams::from(params);
  q_ = std::max(1, p.Q);  // a declared Q of 0 must not divide eq. 9 by zero
  l_safe_ = p.L_safe;
}

PythonEvader::PythonEvader(const PythonEvader& other, py::object strategy)
    : strategy_(std::move(strategy)),
      world_(other.world_),
      who_(other.who_),
      state_(other.state_),
      extra_columns_(other.extra_columns_),
      own_test_(other.own_test_),
      q_(other.q_),
      l_safe_(other.l_safe_) {}

EvaderDecision PythonEvader::decide(const EvaderView& view, Rng& rng) {
  py::gil_scoped_acquire gil;
  PyEvaderView* v = nullptr;
  const py::object pv = evader_view(view, &rng, world_.get(), &v);
  const StreamsOpen<PyEvaderView> open{v};
  const py::object out = strategy_.get().attr("decide")(pv);
  return evader_decision(out, view, {who_, state_, extra_columns_.size()});
}

bool PythonEvader::captured(const EvaderView& view) const {
  if (!own_test_) return no_feasible_direction(view.scan, view.max_step, l_safe_, q_);
  py::gil_scoped_acquire gil;
  PyEvaderView* v = nullptr;
  const py::object out =
      strategy_.get().attr("captured")(evader_view(view, nullptr, world_.get(), &v));
  if (!py::isinstance<py::bool_>(out))
    throw py::type_error(who_ + ": captured(view) must return True or False");
  return out.cast<bool>();
}

std::unique_ptr<EvaderStrategy> PythonEvader::clone() const {
  py::gil_scoped_acquire gil;
  return std::unique_ptr<EvaderStrategy>(
      new PythonEvader(*this, copy_strategy_object(strategy_.get(), who_)));
}

}  // namespace hunt::python
