#include "strategies/param_schema.h"

#include <utility>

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
  return number("tau_deg", 0.0, false, 180.0, false,
                "random rotation angle of the search step, degrees (eq. 1; bcsla Table I: 10)");
}

}  // namespace hunt::schema
