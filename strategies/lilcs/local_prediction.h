// Predicting a lost evader in the robot's own frame (lilcs §II-D).
//
// The robot has no global frame, so a remembered point must follow the frame: after its own
// turn β and step ρ (turn first, then move along the new heading) a point p of the previous
// frame Σ_i^pre is, in the new frame Σ_i,
//     p' = Rot(−β)·(p − ρ·(cos β, sin β)),        a direction d' = Rot(−β)·d.
// The supposed escape: at the last sighting E_rec (in that tick's frame) the evader flees
// directly away from R_i, u = E_rec/|E_rec|, at the robot's own maximum step v:
//     Ê(k) = E_rec + k·v·u, carried through every frame update since.
// u is fixed at the last sighting (B9); the expected direction is toward Ê(k).
// Labels such as (B9) are the decisions listed in docs/decisions.md.
#pragma once

#include "hunt/geometry.h"

namespace hunt::lilcs {

// A point of the previous frame expressed in the frame after the turn β and the step ρ.
Vec2 carry_point(const Vec2& p, double beta, double step);
// A direction of the previous frame expressed in the frame after the turn β.
Vec2 carry_direction(const Vec2& d, double beta);

class LocalPrediction {
 public:
  // The evader is seen at `evader` in the current frame: E_rec and u are reset.
  void observe(const Vec2& evader);
  // The robot's own last motion (as it believes it executed it): the memory follows.
  void carry(double beta, double step);
  // One tick of the supposed escape at `evader_step`: Ê(k) → Ê(k + 1).
  void advance(double evader_step);

  bool valid() const { return valid_; }
  const Vec2& point() const { return point_; }    // Ê in the current frame
  const Vec2& direction() const { return dir_; }  // u in the current frame

 private:
  bool valid_ = false;
  Vec2 point_ = Vec2::Zero();
  Vec2 dir_ = Vec2::UnitX();
};

}  // namespace hunt::lilcs
