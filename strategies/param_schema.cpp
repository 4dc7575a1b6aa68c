#include "strategies/param_schema.h"

#include <utility>

#include "hunt/limits.h"
#include "strategies/direction_optimizer.h"

namespace hunt::schema {

ParamInfo number(std::string name, double def, double lo, bool lo_open, double hi, bool hi_open,
                 std::string help) {
  ParamInfo p;
  p.name = std::move(name);
  p.default_value = def;
  p.type = ParamInfo::Type::Number;
  p.lo = lo;
  p.lo_open = lo_open;
  p.hi = hi;
  p.hi_open = hi_open;
  p.help = std::move(help);
  return p;
}

ParamInfo integer(std::string name, double def, double lo, double hi, std::string help) {
  ParamInfo p = number(std::move(name), def, lo, false, hi, false, std::move(help));
  p.type = ParamInfo::Type::Integer;
  return p;
}

ParamInfo boolean(std::string name, bool def, std::string help) {
  ParamInfo p = number(std::move(name), def ? 1.0 : 0.0, 0.0, false, 1.0, false, std::move(help));
  p.type = ParamInfo::Type::Bool;
  return p;
}

ParamInfo number(std::string name, double lo, bool lo_open, double hi, bool hi_open,
                 std::string help) {
  return number(std::move(name), 0.0, lo, lo_open, hi, hi_open, std::move(help));
}

ParamInfo integer(std::string name, double lo, double hi, std::string help) {
  return integer(std::move(name), 0.0, lo, hi, std::move(help));
}

ParamInfo boolean(std::string name, std::string help) {
  return boolean(std::move(name), false, std::move(help));
}

ParamInfo tau_deg() {
  return number("tau_deg", kDefaultTauDeg, 0.0, false, 180.0, false,
                "random rotation angle of the search step, degrees (eq. 1; bcsla Table I: 10)");
}

ParamInfo d_safe() {
  return number("d_safe", kDefaultDSafe, 0.0, true, kInf, false,
                "direction-optimization safety distance D_safe (eq. 2; bcsla Table I: 0.3)");
}

ParamInfo zeta_rmax_deg() {
  return number("zeta_rmax_deg", kDefaultZetaRmaxDeg, 0.0, true, 180.0, false,
                "maximum turn per step, degrees (eq. 6; bcsla Table I: 90)");
}

ParamInfo q_param() {
  ParamInfo p = integer("Q", kDefaultQ, 4, limits::kMaxDirections,
                        "number of candidate escape directions, a multiple of 4 (eq. 9; bcsla "
                        "Table I: 24)");
  p.multiple_of = 4;
  return p;
}

ParamInfo l_safe() {
  return number("L_safe", kDefaultLSafe, 0.0, true, kInf, false,
                "evader safety distance to every sensed border (eq. 10; bcsla Table I: 0.39)");
}

}  // namespace hunt::schema
