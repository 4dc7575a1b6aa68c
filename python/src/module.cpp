// The compiled part of the Python package `hunt` (python/hunt/__init__.py wraps it). Each
// bind_* function adds one part; python/src/<part>.h says what it holds.
#include <pybind11/pybind11.h>

#include "hunt/errors.h"
#include "output/byte_budget.h"
#include "python/src/cli.h"
#include "python/src/env_core.h"
#include "python/src/episode.h"
#include "python/src/pickling.h"
#include "python/src/python_strategy.h"
#include "python/src/runs.h"
#include "python/src/vector_env.h"
#include "python/src/views.h"
#include "python/src/world_handle.h"

namespace py = pybind11;

PYBIND11_MODULE(_hunt, m) {
  using namespace hunt;
  using namespace hunt::python;
  m.doc() = "hunt: cooperative multi-robot hunting (the compiled part; import hunt)";
  // The command line's exit-2 refusals, as ValueErrors: a bad input ("FILE:LINE:COL: KEY:
  // problem"), a bad option or output location, and an output that would pass its byte budget.
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  auto& usage_error = py::register_exception<UsageError>(m, "UsageError", PyExc_ValueError);
  py::register_exception<OutputBudgetError>(m, "OutputBudgetError", usage_error.ptr());

  bind_world(m);              // World (hunt.load_world)
  bind_views(m);              // TeamView, LocalView, EvaderView
  bind_python_strategies(m);  // strategies registered from Python
  bind_episode(m);            // Episode, Snapshot
  bind_runs(m);               // hunt.run, hunt.batch
  bind_cli(m);                // python3 -m hunt
  bind_env(m);                // ParallelEnv's core
  bind_vector_env(m);         // VectorEnv's core
  bind_pickling(m);           // last: it extends World and Snapshot
}
