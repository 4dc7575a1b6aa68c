// The catch state's ideal position (lilcs §II-C), with r_c = k3·r:
//   N_Γi = 0  "moves toward the evader directly":           P* = E
//   N_Γi = 1  "considers another robot", at r_c from E:      pursue Steps 1–4 with d_ie = r_c (B8a)
//   N_Γi ≥ 2  (n_Πi > 2 and the angle condition held):        P* = E + r_c·(R_i − E)/d_ce
// The case follows the robot's current N_Γi each tick, also while step_catch holds the
// decision without re-judging the condition (B8b).
// Labels such as (B8a) are the decisions listed in docs/decisions.md.
#pragma once

#include "strategies/lilcs/lilcs_params.h"
#include "strategies/lilcs/neighbourhood.h"
#include "strategies/lilcs/pursue.h"

namespace hunt::lilcs {

IdealPosition catch_position(const Neighbourhood& n, const Zones& zones);

}  // namespace hunt::lilcs
