// check_world's problems (include/hunt/check_world.h) with, for each, the part of the world whose
// values decide it: what a reader of a world file needs to report them in the order it reads the
// file (a problem among the values read before a syntax error comes before that error, as when
// the reader checked each value as it went).
#pragma once

#include <string>
#include <vector>

#include "hunt/problem.h"
#include "hunt/strategy_catalog.h"
#include "hunt/world_spec.h"

namespace hunt {

struct CheckedProblem {
  Problem problem;
  // The key path of the part that decides it, in a world file's terms: the value's own key for a
  // check of one value (a list's, "robots[0].pose", for its numbers: a list is checked once all
  // of them are read; "obstacles[2].polygon" for a polygon's shape); an agent ("robots[1]",
  // "evader": its own keys, not the evader's strategy) for the checks across its values; "team",
  // read last before the events, for those across the agents and strategies.
  std::string after;
};

struct WorldCheckOptions {
  // false: the caller drives the robots (Episode(spec, team)), so spec.team's name, parameters
  // and fit to the robots are not checked.
  bool team_strategy = true;
  // false: the caller drives the evader (Episode(spec, team, evader)), so spec.evader_strategy's
  // name, parameters and fit to the evader's kinematics are not checked.
  bool evader_strategy = true;
};

// In the order a world file is read: the header, bounds, obstacles, robots, the evader, its
// strategy, the team's, what spans them (team size, kinematics, each strategy's own check,
// placement), the events.
std::vector<CheckedProblem> world_problems(const WorldSpec& spec, const StrategyCatalog& catalog,
                                           const WorldCheckOptions& options = {});
// The checks of one body's values, at `at`.radius, ... ("robot_defaults": the file's defaults,
// which no agent of the spec may hold any more).
std::vector<CheckedProblem> body_problems(const AgentBody& body, const std::string& at);

}  // namespace hunt
