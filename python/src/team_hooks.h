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
#include "python/src/py_ref.h"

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

// What both kinds of Python team (python_team.h, python_local_team.h) hold and answer: the
// object, its name for messages, its robots' default state name, and the hooks above.
template <class Base>
class PythonTeamBase : public Base {
 public:
  bool needs_robot_visibility() const override { return hooks_.needs_robot_visibility; }
  bool capture_applies() const override { return hooks_.capture_applies; }
  std::vector<std::string> extra_columns() const override { return hooks_.extra_columns; }
  Outcome on_timeout() const override { return timeout_outcome_of(object_.get(), who_); }

 protected:
  // With the GIL held.
  PythonTeamBase(pybind11::object obj, std::string who, std::string state)
      : object_(std::move(obj)), who_(std::move(who)), state_(std::move(state)) {
    hooks_ = TeamHooks::of(object_.get(), who_);
  }
  PythonTeamBase(const PythonTeamBase&) = default;  // PyRef's copy takes the GIL

  PyRef object_;
  std::string who_, state_;
  TeamHooks hooks_;
};

}  // namespace hunt::python
