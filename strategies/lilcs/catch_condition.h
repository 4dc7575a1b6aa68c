// The catch judgement of lilcs §II-B, Steps 1–4: may R_i catch the evader
// now? Evaluated only within x_near of the evader.
//
//   Step 1  N_Γi ≤ 1                      → true ("it has to catch")
//   Step 2  Π_i = {R_i} ∪ {R_j ∈ Γ_i : |R_j − E| ≤ x_near};  n_Πi ≤ 2 → false
//   Step 3  for a base R_base ∈ Π_i, the evader-centred polar frame:
//             n_Πi even: axis on the interior bisector of E→R_base and E→R_near, R_near the
//                        robot of Π_i∖{R_base} with the smallest angle to R_base at E
//             n_Πi odd:  axis along E→R_base
//           Λ_base = the polar angles of every robot of Π_i in it, in [0, 2π)
//   Step 4  true iff some base has one angle in [π/2, π) and one in [π, 3π/2)
//
// B5: the paper says R_base is "randomly chosen" (Step 2) but "there exists" (Step 4); every
// base is tried, deterministically.
// Labels such as (B5) are the decisions listed in docs/decisions.md.
#pragma once

#include <vector>

#include "hunt/geometry.h"
#include "strategies/lilcs/neighbourhood.h"

namespace hunt::lilcs {

// Π_i: R_i first, then the members of Γ_i within x_near of E, in Γ_i's order.
std::vector<Vec2> catch_group(const Neighbourhood& n, double x_near);

// Step 3: the axis of Σ^even_base or Σ^odd_base (a unit vector; its pole is E).
Vec2 base_axis(const std::vector<Vec2>& group, const Vec2& evader, size_t base);

// Step 3: Λ_base, the polar angles in [0, 2π) of every robot of the group (base included) in
// the base's evader-centred frame, in group order.
std::vector<double> base_angles(const std::vector<Vec2>& group, const Vec2& evader, size_t base);

// Step 4 for one Λ: an angle in [π/2, π) and another in [π, 3π/2).
bool rear_quadrants_covered(const std::vector<double>& lambda);

struct CatchJudgement {
  enum class Reason {
    OutsideNear,  // d_ce > x_near: not evaluated (false)
    Alone,        // Step 1: N_Γi ≤ 1 (true)
    TooFew,       // Step 2: n_Πi ≤ 2 (false)
    Enclosed,     // Step 4 holds for some base (true)
    NotEnclosed,  // Step 4 fails for every base (false)
  };
  bool may_catch = false;
  Reason reason = Reason::OutsideNear;
  int n_gamma = 0;
  int n_pi = 0;   // |Π_i| (counted even when not evaluated)
  int base = -1;  // Enclosed: the first base (index in Π_i) for which Step 4 holds
};

CatchJudgement judge_catch(const Neighbourhood& n, double x_near);

}  // namespace hunt::lilcs
