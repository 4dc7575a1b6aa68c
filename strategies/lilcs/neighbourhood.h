// What one robot R_i knows of the hunt in its own frame Σ_i: the evader E and the set Γ_i of
// the neighbours that, from its point of view, also see the evader.
//
// Every function of the LILCS geometry (neighbourhood, catch_condition, pursue,
// catch_motion) takes plain points in one common frame and is covariant: rotating and
// translating all its inputs rotates and translates its output. The robot calls them with
// Σ_i coordinates, in which R_i itself is the origin.
// Labels such as (B4) are the decisions listed in docs/decisions.md.
#pragma once

#include <vector>

#include "hunt/geometry.h"
#include "hunt/observation.h"

namespace hunt::lilcs {

struct Neighbour {
  int id = 0;
  Vec2 p = Vec2::Zero();
};

struct Neighbourhood {
  Vec2 self = Vec2::Zero();      // R_i (the pole of Σ_i when built from a LocalView)
  Vec2 evader = Vec2::Zero();    // E
  std::vector<Neighbour> gamma;  // Γ_i, in the order the robot perceives them

  double d_ce() const { return (self - evader).norm(); }
  int n_gamma() const { return static_cast<int>(gamma.size()); }
};

// B4: R_j ∈ Γ_i iff R_i sees R_j and R_i's measurement gives |R_j − E| ≤ S_max (it cannot
// check R_j's line of sight, nor tell a failed robot from a working one).
Neighbourhood make_neighbourhood(const Vec2& self, const Vec2& evader,
                                 const std::vector<Neighbour>& seen, double s_max);

// The same from what a robot perceives (requires view.evader).
Neighbourhood make_neighbourhood(const LocalView& view, double s_max);

}  // namespace hunt::lilcs
