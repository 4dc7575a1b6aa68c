// What one agent does in one tick, after direction optimization.
#pragma once

namespace hunt {

// Step kinematics: rotate the heading by beta, then move `step` along the new heading.
// When the direction optimizer finds no feasible direction, beta = −ζ_rmax and step = 0.
struct Motion {
  double beta = 0.0;
  double step = 0.0;
  bool feasible = true;  // false: the fallback turn of bcsla eq. 8 (or the evader's right turn)
};

}  // namespace hunt
