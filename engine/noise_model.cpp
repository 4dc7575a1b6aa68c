#include "engine/noise_model.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace hunt {

const schema::ParamTable<NoiseModel>& NoiseModel::table() {
  using namespace schema;
  using P = NoiseModel;
  static const ParamTable<P> t = {
      field(&P::slip_sigma,
            number(kSlipKey, 0.0, false, kInf, false,
                   "wheel slip: each wheel travels (1 + N(0, sigma)) times its commanded distance; "
                   "odometry integrates the commanded motion (engine noise, docs/worlds.md; 0 = "
                   "none)")),
      field(&P::sense_sigma,
            number(kSenseKey, 0.0, false, kInf, false,
                   "perception noise: N(0, sigma^2) on each coordinate of every measured position "
                   "(engine noise, docs/worlds.md; 0 = none)")),
  };
  return t;
}

NoiseModel NoiseModel::from(const Params& team_params) {
  const NoiseModel m = schema::from_params(table(), team_params);
  for (const auto& f : table()) {
    const double v = f.get(m);
    if (!std::isfinite(v) || v < 0.0)
      throw std::invalid_argument("team.params." + f.info.name + " must be finite and >= 0");
  }
  return m;
}

}  // namespace hunt
