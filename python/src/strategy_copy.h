// Team::clone() and friends for a strategy written in Python (docs/python.md "Snapshots"): an
// independent copy with the same memory, so that Episode.snapshot() can carry on from here.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

namespace hunt::python {

// With the GIL held. An object with snapshot() and restore(state): a shallow copy
// (copy.copy) into which obj.snapshot() is restored; else copy.deepcopy(obj) (which any
// picklable object allows). Throws TypeError naming `what` (e.g. "the Python team strategy
// 'ring'") and saying how to make it copyable, when neither works.
pybind11::object copy_strategy_object(const pybind11::object& obj, const std::string& what);

}  // namespace hunt::python
