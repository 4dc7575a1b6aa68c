// Builds the strategy objects a world names. A simple table per kind: adding a strategy
// is one row here plus one entry in catalog.cpp.
#pragma once

#include <memory>

#include "hunt/strategy.h"
#include "hunt/world_spec.h"

namespace hunt {

// Throw std::invalid_argument for a name the table does not know.
std::unique_ptr<Team> make_team_strategy(const WorldSpec& spec);
std::unique_ptr<EvaderStrategy> make_evader_strategy(const WorldSpec& spec);
// The direction optimizer with team.params d_safe and zeta_rmax_deg, or PlannerParams'
// defaults (the papers', 0.3 and 90°) when the team strategy has no such parameters.
std::unique_ptr<MotionPlanner> make_motion_planner(const WorldSpec& spec);

}  // namespace hunt
