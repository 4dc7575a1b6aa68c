// LILCS parameters (lilcs Table I, whose values the OCR lost: docs/lilcs.md gives the
// values used) and the distances derived from them and from the robot's own radius and range.
// Labels such as (B7) are the decisions listed in docs/decisions.md.
#pragma once

#include "hunt/geometry.h"
#include "hunt/world_spec.h"
#include "strategies/param_fields.h"

namespace hunt::lilcs {

struct LilcsParams {
  double alpha_s_deg = 10.0;  // search turn α_s ∈ (0, 45°], degrees (= the BCSLA paper's τ)
  double k1 = 6.25;           // x_far = S_max − k1·r   (x_far ∈ (S/2, 2S/3))
  double k2 = 8.75;           // x_near = S_max − k2·r  (x_near ∈ (S/3, S/2))
  double delta = 0.1;         // Δ, the margin of d_ie = x_near − 2Δ (B7)
  double k3 = 2.5;            // r_c = k3·r < x_near − 2Δ
  int step_catch = 10;        // ticks in catch without re-judging (B2, B8b)
  int step_predict = 20;      // prediction horizon (B9)

  double alpha_s() const { return deg2rad(alpha_s_deg); }
  // The parameter table (catalog entries, these members' defaults); from() reads the team's
  // parameter map through it, missing keys keeping the defaults above.
  static const schema::ParamTable<LilcsParams>& table();
  static LilcsParams from(const Params& p) { return schema::from_params(table(), p); }
};

// The lengths a robot derives from the parameters and its own S_max and r:
// everything here is a distance, so it lives in no frame at all.
struct Zones {
  double x_far = 1.75;
  double x_near = 1.25;
  double delta = 0.1;
  double r_c = 0.5;
  double s_max = 3.0;  // the range within which it sees (and assumes others see)

  static Zones of(const LilcsParams& p, double sensing_range, double radius);
  // d_ie (pursue Step 3): x_far beyond x_far, else x_near − 2Δ, so a robot closes in zone
  // by zone and waits at x_near − 2Δ until the catch condition holds.
  double approach_distance(double d_ce) const {
    return d_ce > x_far ? x_far : x_near - 2.0 * delta;
  }
};

}  // namespace hunt::lilcs
