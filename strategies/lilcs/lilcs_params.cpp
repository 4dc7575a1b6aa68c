#include "strategies/lilcs/lilcs_params.h"

#include <cmath>

namespace hunt::lilcs {

LilcsParams LilcsParams::from(const Params& p) {
  LilcsParams out;
  const auto get = [&](const char* key, double fallback) {
    const auto it = p.find(key);
    return it == p.end() ? fallback : it->second;
  };
  out.alpha_s = deg2rad(get("alpha_s_deg", rad2deg(out.alpha_s)));
  out.k1 = get("k1", out.k1);
  out.k2 = get("k2", out.k2);
  out.delta = get("delta", out.delta);
  out.k3 = get("k3", out.k3);
  out.step_catch = static_cast<int>(std::lround(get("step_catch", out.step_catch)));
  out.step_predict = static_cast<int>(std::lround(get("step_predict", out.step_predict)));
  return out;
}

Zones Zones::of(const LilcsParams& p, double sensing_range, double radius) {
  Zones z;
  z.s_max = sensing_range;
  z.x_far = sensing_range - p.k1 * radius;
  z.x_near = sensing_range - p.k2 * radius;
  z.delta = p.delta;
  z.r_c = p.k3 * radius;
  return z;
}

}  // namespace hunt::lilcs
