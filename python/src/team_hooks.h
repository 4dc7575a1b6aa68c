// What the loop asks any team once it is built and after its episode (hunt::Team's hooks, and
// EvaderStrategy's extra columns), read from a Python strategy object's optional methods of
// the same names: extra_columns(), summary_block(), capture_applies(),
// needs_robot_visibility(), on_timeout(). Absent methods give hunt::Team's defaults.
#pragma once

#include <pybind11/pybind11.h>

#include <optional>
#include <string>
#include <vector>

#include "hunt/strategy.h"

namespace hunt::python {

struct TeamHooks {
  std::vector<std::string> extra_columns;
  bool capture_applies = true;
  bool needs_robot_visibility = false;

  // With the GIL held; throws ValueError/TypeError naming `who` for a malformed answer.
  static TeamHooks of(const pybind11::object& obj, const std::string& who);
};

// What a summary_block() method returned, as a SummaryBlock: None, or (name, {key: value})
// with values numbers, bools (0/1, whole), ints (whole) or None (null). With the GIL held.
std::optional<SummaryBlock> summary_block_from(const pybind11::handle& answer,
                                               const std::string& who);
// obj.on_timeout(): "timeout" (also when absent) or "goal_reached". Takes the GIL.
Outcome timeout_outcome_of(const pybind11::object& obj, const std::string& who);
// Why `name` cannot be a trace.csv column or a summary block/fact name, or "".
std::string column_name_problem(const std::string& name);

}  // namespace hunt::python
