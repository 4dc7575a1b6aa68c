#include "strategies/lilcs/lilcs_params.h"

namespace hunt::lilcs {

const schema::ParamTable<LilcsParams>& LilcsParams::table() {
  using namespace schema;
  using P = LilcsParams;
  static const ParamTable<P> t = {
      field(&P::alpha_s_deg, number("alpha_s_deg", 0.0, true, 45.0, false,
                                    "search turn angle alpha_s, degrees, in (0, 45] (sec. II-A; "
                                    "proposed 10 = BCSLA tau)")),
      field(&P::k1, number("k1", 0.0, false, kInf, false,
                           "x_far = S_max - k1 r, x_far in (S/2, 2S/3) => k1 in (5, 7.5) (proposed "
                           "6.25: x_far 1.75)")),
      field(&P::k2,
            number("k2", 0.0, false, kInf, false,
                   "x_near = S_max - k2 r, x_near in (S/3, S/2) => k2 in (7.5, 10) (proposed 8.75: "
                   "x_near 1.25)")),
      field(&P::delta,
            number("delta", 0.0, false, kInf, false,
                   "margin Delta: pursue waits at x_near - 2 Delta inside x_far (proposed 0.1)")),
      field(&P::k3, number("k3", 0.0, true, kInf, false,
                           "catch radius r_c = k3 r < x_near - 2 Delta (proposed 2.5: r_c 0.5)")),
      field(
          &P::step_catch,
          integer(
              "step_catch", 1, 1e9,
              "ticks a catch decision lasts without re-judging the catch condition (proposed 10)")),
      field(&P::step_predict,
            integer("step_predict", 0, 1e9,
                    "prediction horizon: ticks of predict before searching again (proposed 20)")),
  };
  return t;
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
