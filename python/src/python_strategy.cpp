#include "python/src/python_strategy.h"

#include <pybind11/stl.h>

#include <cmath>
#include <limits>

#include "engine/text_rules.h"
#include "hunt/limits.h"
#include "hunt/problem.h"
#include "hunt/registry.h"
#include "python/src/decisions.h"
#include "python/src/python_evader.h"
#include "python/src/python_local_team.h"
#include "python/src/python_team.h"
#include "python/src/world_handle.h"

namespace py = pybind11;

namespace hunt::python {

namespace {

Kinematics kinematics_of(const std::string& k) {
  if (k == "step") return Kinematics::Step;
  if (k == "omni") return Kinematics::Omni;
  if (k == "differential") return Kinematics::Differential;
  throw py::value_error("kinematics '" + k + "': expected step, omni or differential");
}

StrategyInfo strategy_info(const PyStrategyInfo& in, StrategyInfo::Kind kind) {
  const std::string what =
      std::string(kind == StrategyInfo::Kind::Team ? "team" : "evader") + " strategy";
  if (const std::string p = strategy_name_problem(in.name); !p.empty())
    throw py::value_error(what + ": " + p);
  StrategyInfo info;
  info.name = in.name;
  info.kind = kind;
  info.summary = in.summary.empty() ? "a " + what + " written in Python" : in.summary;
  info.min_robots = in.min_robots;
  if (in.max_robots > 0) info.max_robots = in.max_robots;
  info.capture_applies = in.capture_applies;
  info.kinematics.clear();
  for (const auto& k : in.kinematics) info.kinematics.push_back(kinematics_of(k));
  for (const PyParam& q : in.params) {
    const std::string where = what + " '" + in.name + "': params: " + q.name;
    ParamInfo p;
    p.name = q.name;
    if (q.name.empty()) throw py::value_error(what + " '" + in.name + "': params: a key is empty");
    if (const std::string problem = param_name_problem(q.name); !problem.empty())
      throw py::value_error(what + " '" + in.name + "': params: " + problem);
    if (!std::isfinite(q.default_value))
      throw py::value_error(where + ": the default must be a finite number");
    if (std::abs(q.default_value) > limits::kMaxParamMagnitude)
      throw py::value_error(where + ": the default is beyond the loader's bound of 1e9");
    p.default_value = q.default_value;
    p.type = q.type == "bool"      ? ParamInfo::Type::Bool
             : q.type == "integer" ? ParamInfo::Type::Integer
                                   : ParamInfo::Type::Number;
    if (p.type == ParamInfo::Type::Bool) {  // false or true, as 0 and 1
      if (q.has_lo || q.has_hi) throw py::value_error(where + ": a bool takes no range");
      p.lo = 0.0;
      p.hi = 1.0;
    }
    if (q.has_lo) p.lo = q.lo;
    if (q.has_hi) p.hi = q.hi;
    p.lo_open = q.lo_open;
    p.hi_open = q.hi_open;
    p.help = q.help.empty() ? "a parameter of the Python strategy " + in.name : q.help;
    info.params.push_back(p);
  }
  return info;
}

const char* factories_name(StrategyInfo::Kind kind) {
  return kind == StrategyInfo::Kind::Team ? "_team_factories" : "_evader_factories";
}

// Takes the name in the module's dict first (so the lookup below always finds it), and gives
// it back if the registry refuses.
void add_factory(const StrategyInfo& info, const py::object& factory, py::module_ m,
                 const std::function<void()>& register_it) {
  if (!PyCallable_Check(factory.ptr())) throw py::type_error("the factory must be callable");
  py::dict factories = m.attr(factories_name(info.kind));
  if (factories.contains(info.name))
    throw py::value_error(std::string(info.kind == StrategyInfo::Kind::Team ? "team" : "evader") +
                          " strategy '" + info.name + "' is already registered");
  factories[py::str(info.name)] = factory;
  try {
    register_it();
  } catch (...) {
    PyDict_DelItemString(factories.ptr(), info.name.c_str());
    throw;
  }
}

py::object factory_result(StrategyInfo::Kind kind, const std::string& name,
                          const py::object& world) {
  py::dict f = py::module_::import("hunt._hunt").attr(factories_name(kind));
  return f[py::str(name)](world);
}

}  // namespace

std::string python_name(const py::handle& obj) {
  const py::handle type = py::type::handle_of(obj);
  const std::string module = py::str(py::getattr(type, "__module__", py::str("?")));
  const std::string qualname = py::str(py::getattr(type, "__qualname__", py::str("?")));
  return "python:" + module + "." + qualname;
}

std::unique_ptr<Team> team_from_object(py::object obj, const std::string& who,
                                       const std::string& state, py::object world,
                                       const WorldSpec& spec) {
  if (py::hasattr(obj, "make_controller"))
    return std::make_unique<PythonLocalTeam>(std::move(obj), who, state, spec);
  return std::make_unique<PythonTeam>(std::move(obj), who, state, std::move(world));
}

void register_python_team(const PyStrategyInfo& in, py::object factory, py::object check,
                          py::module_ m) {
  if (!check.is_none() && !PyCallable_Check(check.ptr()))
    throw py::type_error("check must be callable or None");
  StrategyInfo info = strategy_info(in, StrategyInfo::Kind::Team);
  if (!check.is_none())
    info.check = [name = info.name](const WorldSpec& spec) {
      py::gil_scoped_acquire gil;
      py::dict checks = py::module_::import("hunt._hunt").attr("_team_checks");
      std::vector<Problem> out;
      for (py::handle item : checks[py::str(name)](WorldHandle::of(spec))) {
        const auto [key, text] = item.cast<std::pair<std::string, std::string>>();
        out.push_back({key, text, "", {}});
      }
      return out;
    };
  add_factory(info, factory, m, [&] {
    const std::string name = info.name;
    register_team_strategy(info, [name](const WorldSpec& spec) -> std::unique_ptr<Team> {
      py::gil_scoped_acquire gil;
      py::object world = py::cast(WorldHandle::of(spec));
      py::object obj = factory_result(StrategyInfo::Kind::Team, name, world);
      return team_from_object(std::move(obj), "the Python team strategy '" + name + "'", name,
                              std::move(world), spec);
    });
  });
  if (!check.is_none()) py::dict(m.attr("_team_checks"))[py::str(info.name)] = check;
}

void register_python_evader(const PyStrategyInfo& in, py::object factory, py::module_ m) {
  const StrategyInfo info = strategy_info(in, StrategyInfo::Kind::Evader);
  add_factory(info, factory, m, [&] {
    const std::string name = info.name;
    register_evader_strategy(
        info, [name](const WorldSpec& spec) -> std::unique_ptr<EvaderStrategy> {
          py::gil_scoped_acquire gil;
          py::object world = py::cast(WorldHandle::of(spec));
          py::object obj = factory_result(StrategyInfo::Kind::Evader, name, world);
          return std::make_unique<PythonEvader>(std::move(obj),
                                                "the Python evader strategy '" + name + "'", name,
                                                std::move(world), spec.evader_strategy.params);
        });
  });
}

void bind_python_strategies(py::module_& m) {
  m.attr("_team_factories") = py::dict();
  m.attr("_team_checks") = py::dict();  // a team strategy's check(world), by name
  m.attr("_evader_factories") = py::dict();
  py::class_<PyParam>(m, "_Param")
      .def(py::init<>())
      .def_readwrite("name", &PyParam::name)
      .def_readwrite("type", &PyParam::type)
      .def_readwrite("help", &PyParam::help)
      .def_readwrite("default", &PyParam::default_value)
      .def_readwrite("lo", &PyParam::lo)
      .def_readwrite("hi", &PyParam::hi)
      .def_readwrite("has_lo", &PyParam::has_lo)
      .def_readwrite("has_hi", &PyParam::has_hi)
      .def_readwrite("lo_open", &PyParam::lo_open)
      .def_readwrite("hi_open", &PyParam::hi_open);
  py::class_<PyStrategyInfo>(m, "_StrategyInfo")
      .def(py::init<>())
      .def_readwrite("name", &PyStrategyInfo::name)
      .def_readwrite("summary", &PyStrategyInfo::summary)
      .def_readwrite("params", &PyStrategyInfo::params)
      .def_readwrite("kinematics", &PyStrategyInfo::kinematics)
      .def_readwrite("min_robots", &PyStrategyInfo::min_robots)
      .def_readwrite("max_robots", &PyStrategyInfo::max_robots)
      .def_readwrite("capture_applies", &PyStrategyInfo::capture_applies);
  m.def(
      "_register_team_strategy",
      [m](const PyStrategyInfo& info, py::object factory, py::object check) {
        register_python_team(info, std::move(factory), std::move(check), m);
      },
      py::arg("info"), py::arg("factory"), py::arg("check") = py::none());
  m.def(
      "_register_evader_strategy",
      [m](const PyStrategyInfo& info, py::object factory) {
        register_python_evader(info, std::move(factory), m);
      },
      py::arg("info"), py::arg("factory"));
}

}  // namespace hunt::python
