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

// The search turn τ of eq. 1, degrees, an entry of several tables (bcsla, greedy, the evaders'):
// one name, range and help for the paper's one parameter.
ParamInfo tau_deg();

}  // namespace hunt::schema
