// Python objects as the engine's strategies, and strategies registered from Python by name
// (hunt.register_team_strategy / hunt.register_evader_strategy): the loader then knows the
// name and its parameters, and every episode of a world naming it, in this process (hunt.run,
// hunt.Episode, hunt.batch, `python3 -m hunt --import MODULE COMMAND`), asks the factory for a
// new object.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

#include "hunt/strategy.h"
#include "hunt/world_spec.h"

namespace hunt::python {

// A team object as a hunt::Team: a local team (python/src/python_local_team.h) when it has
// make_controller(robot_id), else a global one (python/src/python_team.h; TypeError without
// decide). With the GIL held. `world`: the episode's hunt.World; `spec` the episode's world.
std::unique_ptr<Team> team_from_object(pybind11::object obj, const std::string& who,
                                       const std::string& state, pybind11::object world,
                                       const WorldSpec& spec);

// The provenance of an object that drives a team without being registered:
// "python:<module>.<qualname>" of its class (summary.json's "strategy").
std::string python_name(const pybind11::handle& obj);

// A parameter as python/hunt/strategies.py hands it over.
struct PyParam {
  std::string name, type, help;  // type: number, integer, bool
  double default_value = 0, lo = 0, hi = 0;
  bool has_lo = false, has_hi = false, lo_open = false, hi_open = false;
};

struct PyStrategyInfo {
  std::string name, summary;
  std::vector<PyParam> params;
  std::vector<std::string> kinematics;  // step, omni, differential
  int min_robots = 1, max_robots = 0;   // 0: no bound
  bool capture_applies = true;
};

// Registers `factory(world) -> object` under info.name (kept in the module `m`'s
// _team_factories / _evader_factories, looked up under the GIL for every episode). Throws
// ValueError for a bad or taken name or a bad parameter, TypeError for a factory that is not
// callable. A team's `check`, when not None, is its StrategyInfo::check: check(world) returns
// (key, text) pairs, the problems it finds (kept in `_team_checks` as the factory is, called
// under the GIL wherever the world is checked); TypeError when it is not callable.
void register_python_team(const PyStrategyInfo& info, pybind11::object factory,
                          pybind11::object check, pybind11::module_ m);
void register_python_evader(const PyStrategyInfo& info, pybind11::object factory,
                            pybind11::module_ m);

void bind_python_strategies(pybind11::module_& m);

}  // namespace hunt::python
