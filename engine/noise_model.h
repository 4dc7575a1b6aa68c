// The loop's noise model (the LILCS paper's motivation; docs/worlds.md "Noise"): wheel slip on a
// step robot's executed turn-and-step and Gaussian perception noise on measured positions, read
// from the team strategy's parameters `slip_sigma` and `sense_sigma` (default 0: no noise). The
// strategies that expose it list its table's entries among their own.
#pragma once

#include "hunt/world_spec.h"
#include "strategies/param_fields.h"

namespace hunt {

struct NoiseModel {
  static constexpr const char* kSlipKey = "slip_sigma";
  static constexpr const char* kSenseKey = "sense_sigma";
  // Wheel slip: each of a step robot's two wheels (separation 2r) travels (1 + σ·N(0,1))
  // times its commanded distance, independently for the turn and for the step.
  double slip_sigma = 0.0;
  // Perception: N(0, σ²) added to each coordinate of every measured position.
  double sense_sigma = 0.0;

  // The parameter table (catalog entries, these members' defaults).
  static const schema::ParamTable<NoiseModel>& table();
  // From the team strategy's parameters, keys absent = 0. Throws std::invalid_argument for a
  // sigma that is not finite and >= 0.
  static NoiseModel from(const Params& team_params);
  bool slip() const { return slip_sigma > 0.0; }
  bool sense() const { return sense_sigma > 0.0; }
};

}  // namespace hunt
