// The pursue decision of lilcs §II-B when the catch condition fails:
//
//   Step 1  Γ_i = ∅ → Step 4; else R_min = argmin_{R_j ∈ Γ_i} ∠(R_i, E, R_j), the angle ϕ_min
//   Step 2  ς = 2π/3 if N_Γi ≤ 2, else 2π/(N_Γi + 1);  ϕ_min < ς → Step 3, else Step 4
//   Step 3  P* on the ray E→R_min rotated by s·ς, at d_ie from E (cooperate with R_min)
//   Step 4  P* on the ray E→R_i at d_ie from E (its own intention)
//
// with d_ie = x_far beyond x_far and x_near − 2Δ inside (Zones::approach_distance, B7).
// B6, the rotation sign: s = sign(cross(R_min − E, R_i − E)), +1 on 0, so R_i is pushed to
// its own side of R_min and two robots spread apart instead of crossing.
// Labels such as (B7) are the decisions listed in docs/decisions.md.
#pragma once

#include "hunt/geometry.h"
#include "strategies/lilcs/lilcs_params.h"
#include "strategies/lilcs/neighbourhood.h"

namespace hunt::lilcs {

// ς = 2π / max(3, N_Γi + 1): the even spread of N_Γi + 1 robots, at least three assumed.
double cooperation_angle(int n_gamma);

// B6: +1 if R_i lies counter-clockwise of R_min seen from E (or on its ray), else −1.
int rotation_sign(const Vec2& evader, const Vec2& r_min, const Vec2& self);

struct IdealPosition {
  Vec2 p = Vec2::Zero();
  int partner = 0;        // R_min's id when cooperating (Step 3), else 0
  double phi_min = -1.0;  // ϕ_min (radians), −1 when Γ_i is empty
};

// Steps 1–4 with a given distance d_ie from the evader.
IdealPosition cooperative_position(const Neighbourhood& n, double d_ie);

// The pursue ideal position: Steps 1–4 with d_ie = zones.approach_distance(d_ce).
IdealPosition pursue_position(const Neighbourhood& n, const Zones& zones);

}  // namespace hunt::lilcs
