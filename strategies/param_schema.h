// Helpers to declare strategy parameters for the catalog (shared by every family).
#pragma once

#include <limits>
#include <string>

#include "hunt/strategy_catalog.h"

namespace hunt::schema {

constexpr double kInf = std::numeric_limits<double>::infinity();

ParamInfo number(std::string name, double def, double lo, bool lo_open, double hi, bool hi_open,
                 std::string help);
ParamInfo integer(std::string name, double def, double lo, double hi, std::string help);
ParamInfo boolean(std::string name, bool def, std::string help);
// The same without a default, for a parameter table entry (strategies/param_fields.h), whose
// default is its struct member's initializer.
ParamInfo number(std::string name, double lo, bool lo_open, double hi, bool hi_open,
                 std::string help);
ParamInfo integer(std::string name, double lo, double hi, std::string help);
ParamInfo boolean(std::string name, std::string help);

constexpr double kDefaultTauDeg = 10.0;  // bcsla Table I
constexpr int kDefaultQ = 24;
constexpr double kDefaultLSafe = 0.39;

// Parameters several strategies share, with the papers' defaults (bcsla Table I).
ParamInfo tau_deg();        // search turn, degrees (kDefaultTauDeg)
ParamInfo d_safe();         // direction-optimization safety distance (0.3)
ParamInfo zeta_rmax_deg();  // maximum turn per step, degrees (90)
ParamInfo q_param();        // evader candidate directions (24)
ParamInfo l_safe();         // evader safety distance (0.39)

}  // namespace hunt::schema
