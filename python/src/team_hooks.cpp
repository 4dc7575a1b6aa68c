#include "python/src/team_hooks.h"

#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "recording/trace_budget.h"
#include "recording/trace_writer.h"

namespace py = pybind11;

namespace hunt::python {

namespace {

// summary.json's own keys: a strategy's block may not take one.
const std::set<std::string>& summary_keys() {
  static const std::set<std::string> k = {
      "world",     "strategy",   "evader_strategy", "seed",        "random",       "outcome",
      "captured",  "steps",      "capture_step",    "first_seen",  "robots",       "failed_robots",
      "teleports", "collisions", "min_clearance",   "fingerprint", "wall_seconds", "max_steps",
      "dt",        "world_file", "capture",         "narrative",   "team_params",  "evader_params"};
  return k;
}

bool call_bool(const py::object& obj, const char* method, bool fallback, const std::string& who) {
  if (!py::hasattr(obj, method)) return fallback;
  const py::object v = obj.attr(method)();
  if (!py::isinstance<py::bool_>(v))
    throw py::type_error(who + ": " + method + "() must return True or False");
  return v.cast<bool>();
}

}  // namespace

std::string column_name_problem(const std::string& name) {
  if (name.empty()) return "a name is not empty";
  if (name.size() > static_cast<size_t>(kMaxStateChars))
    return "'" + name + "' is longer than " + std::to_string(kMaxStateChars) + " bytes";
  for (const char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
      return "'" + name + "': a name holds letters, digits, '_' and '-' only";
  return "";
}

TeamHooks TeamHooks::of(const py::object& obj, const std::string& who) {
  TeamHooks h;
  if (py::hasattr(obj, "extra_columns")) {
    const py::object cols = obj.attr("extra_columns")();
    if (!py::isinstance<py::sequence>(cols) || py::isinstance<py::str>(cols))
      throw py::type_error(who + ": extra_columns() must return a list of column names");
    // trace.csv's own columns, and the sensor columns a run may add after the extra ones.
    std::set<std::string> taken = {"step",    "time",  "agent",  "role",    "x",       "y",
                                   "heading", "state", "leader", "ideal_x", "ideal_y", "failed"};
    for (const auto& s : sensor_columns()) taken.insert(s);
    for (const py::handle c : cols) {
      if (!py::isinstance<py::str>(c))
        throw py::type_error(who + ": extra_columns(): every name is a string");
      const std::string name = c.cast<std::string>();
      if (const std::string p = column_name_problem(name); !p.empty())
        throw py::value_error(who + ": extra_columns(): " + p);
      if (!taken.insert(name).second)
        throw py::value_error(who + ": extra_columns(): '" + name +
                              "' is taken (trace.csv's own column, a sensor column or listed "
                              "twice)");
      h.extra_columns.push_back(name);
    }
  }
  h.capture_applies = call_bool(obj, "capture_applies", true, who);
  h.needs_robot_visibility = call_bool(obj, "needs_robot_visibility", false, who);
  return h;
}

std::optional<SummaryBlock> summary_block_from(const py::handle& b, const std::string& who) {
  if (b.is_none()) return std::nullopt;
  const std::string form = who + ": summary_block() must return None or (name, {key: value})";
  if (!py::isinstance<py::tuple>(b) || py::len(b) != 2) throw py::type_error(form);
  const py::tuple t = b.cast<py::tuple>();
  if (!py::isinstance<py::str>(t[0]) || !py::isinstance<py::dict>(t[1])) throw py::type_error(form);
  SummaryBlock block;
  block.name = t[0].cast<std::string>();
  if (const std::string p = column_name_problem(block.name); !p.empty())
    throw py::value_error(who + ": summary_block(): the block's name: " + p);
  if (summary_keys().count(block.name))
    throw py::value_error(who + ": summary_block(): '" + block.name +
                          "' is a key of summary.json itself; name the block after the strategy");
  for (const auto& [k, v] : t[1].cast<py::dict>()) {
    if (!py::isinstance<py::str>(k)) throw py::type_error(form + ": keys are strings");
    SummaryValue sv;
    sv.key = k.cast<std::string>();
    if (const std::string p = column_name_problem(sv.key); !p.empty())
      throw py::value_error(who + ": summary_block(): " + p);
    if (v.is_none()) {
      sv.null = true;
    } else if (py::isinstance<py::bool_>(v)) {
      sv.value = v.cast<bool>() ? 1.0 : 0.0;
      sv.integer = true;
    } else if (py::isinstance<py::int_>(v)) {
      sv.value = v.cast<double>();
      sv.integer = true;
    } else {
      try {
        sv.value = v.cast<double>();
      } catch (const py::cast_error&) {
        throw py::type_error(who + ": summary_block(): '" + sv.key +
                             "': a fact is a number, a bool or None");
      }
      if (!std::isfinite(sv.value))
        throw py::value_error(who + ": summary_block(): '" + sv.key +
                              "': a fact is finite (None for a fact that does not apply)");
    }
    block.values.push_back(std::move(sv));
  }
  return block;
}

Outcome timeout_outcome_of(const py::object& obj, const std::string& who) {
  py::gil_scoped_acquire gil;
  if (!py::hasattr(obj, "on_timeout")) return Outcome::Timeout;
  const py::object v = obj.attr("on_timeout")();
  const std::string s = py::isinstance<py::str>(v) ? v.cast<std::string>() : std::string("?");
  if (s == "timeout") return Outcome::Timeout;
  if (s == "goal_reached") return Outcome::GoalReached;
  throw py::value_error(who + ": on_timeout() must return 'timeout' or 'goal_reached'");
}

}  // namespace hunt::python
