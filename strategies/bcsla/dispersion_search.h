// The dispersion-search strategy of state q1 (bcsla §4.1, eq. 1): a robot
// that sees other robots moves away from the nearest one, otherwise it turns randomly by
// ±τ. The result is an ideal direction for direction optimization, with the full step.
#pragma once

#include <optional>
#include <vector>

#include "hunt/observation.h"
#include "hunt/rng.h"
#include "strategies/bcsla/id_index.h"

namespace hunt::bcsla {

// Eq. 1. b1 = 1 (p_near given): [x_r, y_r] = (p_c − p_near)/|p_c − p_near|. b1 = 0:
// [x_r, y_r] = Rot(−τ·sig_ρ)[x_d, y_d], sig_ρ = −1 if ρ < 0.5 else +1, ρ ~ U[0, 1) from
// `rng` (drawn only when b1 = 0). A p_near on p_c (no direction away) counts as b1 = 0.
Vec2 dispersion_direction(const Vec2& p_c, double heading, const std::optional<Vec2>& p_near,
                          double tau, Rng& rng);

// p_near: the nearest normal robot that `self` sees (RobotObs::sees_robots), with its
// communicated position; none when it sees no normal robot (b1 = 0). A failed robot sends
// nothing, so it drops out of this set too; direction optimization still avoids it as an
// obstacle. Of equally near ones, the first in `normal` order wins.
// `index` maps ids to positions in `normal` (built once per tick): the cost is
// O(|self.sees_robots|), so a tick's search is O(N) over the team, not O(N²).
std::optional<Vec2> nearest_seen_robot(const RobotObs& self, const std::vector<RobotObs>& normal,
                                       const IdIndex& index);
// The same, building the index itself (O(N) per call: for a single query).
std::optional<Vec2> nearest_seen_robot(const RobotObs& self, const std::vector<RobotObs>& normal);

// The id index of a listing of robots.
IdIndex robot_index(const std::vector<RobotObs>& robots);

}  // namespace hunt::bcsla
