// The compiled part of the Python package `hunt` (python/hunt/__init__.py wraps it):
// worlds, episodes, Python team strategies, the environment core, and batches.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <map>
#include <string>

#include "experiments/batch.h"
#include "output/interrupts.h"
#include "hunt/episode.h"
#include "hunt/problem.h"
#include "hunt/registry.h"
#include "hunt/world_loader.h"
#include "python/src/env_core.h"
#include "python/src/pickling.h"
#include "python/src/python_team.h"
#include "python/src/simulation.h"
#include "python/src/summary_dict.h"
#include "python/src/vector_env.h"
#include "python/src/world_handle.h"
#include "hunt/errors.h"

namespace py = pybind11;

namespace hunt::python {
namespace {

// Registers a team strategy whose factory is a Python callable: factory(world) -> an object
// with decide(view). The callable is kept in the module's `_team_factories` dict (not in C++
// statics, which would outlive the interpreter), looked up under the GIL for every episode.
// `check`, when not None, is the strategy's own check (StrategyInfo::check): check(world) returns
// (key, text) pairs, the problems it finds; kept in `_team_checks` as the factory is.
void register_python_team(const std::string& name, pybind11::object factory,
                          const std::string& summary, const std::map<std::string, double>& params,
                          pybind11::object check, pybind11::module_ m) {
  if (!PyCallable_Check(factory.ptr())) throw pybind11::type_error("factory must be callable");
  if (!check.is_none() && !PyCallable_Check(check.ptr()))
    throw pybind11::type_error("check must be callable or None");
  StrategyInfo info;
  info.name = name;
  info.kind = StrategyInfo::Kind::Team;
  info.summary = summary.empty() ? "a team strategy written in Python" : summary;
  info.kinematics = {Kinematics::Step};
  for (const auto& [key, value] : params) {
    if (!std::isfinite(value))
      throw pybind11::value_error("params: " + key + ": the default must be a finite number");
    ParamInfo p;
    p.name = key;
    p.default_value = value;
    p.help = "a parameter of the Python strategy " + name;
    info.params.push_back(p);
  }
  if (!check.is_none())
    info.check = [name](const WorldSpec& spec) {
      pybind11::gil_scoped_acquire gil;
      pybind11::dict checks = pybind11::module_::import("hunt._hunt").attr("_team_checks");
      std::vector<Problem> out;
      for (pybind11::handle item : checks[pybind11::str(name)](WorldHandle::of(spec))) {
        const auto [key, text] = item.cast<std::pair<std::string, std::string>>();
        out.push_back({key, text, "", {}});
      }
      return out;
    };
  pybind11::dict factories = m.attr("_team_factories");
  if (factories.contains(name))
    throw pybind11::value_error("team strategy '" + name + "' is already registered");
  register_team_strategy(info, [name](const WorldSpec& spec) -> std::unique_ptr<Team> {
    pybind11::gil_scoped_acquire gil;
    pybind11::dict f = pybind11::module_::import("hunt._hunt").attr("_team_factories");
    pybind11::object strategy = f[pybind11::str(name)](WorldHandle::of(spec));
    return std::make_unique<PythonTeam>(std::move(strategy), name);
  });
  factories[pybind11::str(name)] = factory;
  if (!check.is_none()) pybind11::dict(m.attr("_team_checks"))[pybind11::str(name)] = check;
}

}  // namespace
}  // namespace hunt::python

PYBIND11_MODULE(_hunt, m) {
  using namespace hunt;
  using namespace hunt::python;
  m.doc() = "hunt: cooperative multi-robot hunting (the compiled part; import hunt)";
  // The loader's error: "FILE:LINE:COL: KEY: problem", a ValueError.
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<UsageError>(m, "UsageError", PyExc_ValueError);
  m.attr("_team_factories") = py::dict();
  m.attr("_team_checks") = py::dict();

  py::class_<WorldHandle>(m, "World", "A loaded world file with its overrides (hunt.load_world).")
      .def_property_readonly("path", [](const WorldHandle& w) { return w.path; })
      .def_property_readonly("overrides", [](const WorldHandle& w) { return w.overrides; })
      .def_property_readonly("name", [](const WorldHandle& w) { return w.base->name; })
      .def_property_readonly("seed", [](const WorldHandle& w) { return w.base->seed; })
      .def_property_readonly("max_steps", [](const WorldHandle& w) { return w.base->max_steps; })
      .def_property_readonly("dt", [](const WorldHandle& w) { return w.base->dt; })
      .def_property_readonly("robot_ids",
                             [](const WorldHandle& w) {
                               std::vector<int> ids;
                               for (const auto& r : w.base->robots) ids.push_back(r.id);
                               return ids;
                             })
      .def_property_readonly("team_strategy",
                             [](const WorldHandle& w) { return w.base->team.name; })
      .def_property_readonly("team_params",
                             [](const WorldHandle& w) { return w.base->team.params; })
      .def_property_readonly("evader_strategy",
                             [](const WorldHandle& w) { return w.base->evader_strategy.name; })
      .def("__repr__", [](const WorldHandle& w) { return "<hunt.World '" + w.base->name + "'>"; });

  m.def("_load_world", &WorldHandle::load, py::arg("path"), py::arg("overrides"));
  m.def(
      "_run",
      [](const WorldHandle& w, std::optional<uint64_t> seed, py::object team) {
        // The bare loop: no recorder beside the episode's own.
        const auto spec = w.spec_for(seed);
        std::unique_ptr<Episode> e =
            team.is_none() ? std::make_unique<Episode>(*spec)
                           : std::make_unique<Episode>(
                                 *spec, std::make_unique<PythonTeam>(std::move(team), "python"));
        run_interruptibly(*e);
        return summary_dict(e->summary_json(false));
      },
      py::arg("world"), py::arg("seed") = py::none(), py::arg("team") = py::none());
  m.def(
      "_register_team_strategy",
      [m](const std::string& name, py::object factory, const std::string& summary,
          const std::map<std::string, double>& params, py::object check) {
        register_python_team(name, std::move(factory), summary, params, std::move(check), m);
      },
      py::arg("name"), py::arg("factory"), py::arg("summary") = "",
      py::arg("params") = std::map<std::string, double>{}, py::arg("check") = py::none());
  m.def(
      "_batch",
      [](const std::string& sweep, const std::string& out, int jobs, bool reproducible) {
        BatchOptions o;
        o.sweep = sweep;
        o.out = out;
        o.jobs = jobs;
        o.quiet = true;
        o.reproducible = reproducible;
        // Ctrl-C stops the batch as it stops `hunt batch` (output/interrupts.h), for this call
        // only: the interpreter's own handlers are back when it returns.
        StopFlags stop;
        o.stop = &stop;
        StopSignalScope signals(stop);
        py::gil_scoped_release nogil;  // worker threads take it for Python strategies
        return batch_command(o);
      },
      py::arg("sweep"), py::arg("out"), py::arg("jobs"), py::arg("reproducible"));

  bind_python_team(m);
  bind_simulation(m);
  bind_env(m);
  bind_vector_env(m);
  bind_pickling(m);  // last: it extends World and Snapshot
}
