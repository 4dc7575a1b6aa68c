// Pickling (and copy.deepcopy) of hunt.World and hunt.Snapshot, so that environments holding
// them can be sent to other processes (SuperSuit's concat_vec_envs_v1, spawn-based vector
// environments). A world travels as its resolved YAML (every default explicit, its
// `randomize:` block still to be drawn) with its path and overrides, so the other process
// needs no file; a snapshot as the world of its episode and the ticks done, and is taken
// again there by running that world from the start (only a snapshot of the world's own
// strategies can be: a Python team's memory is a Python object).
#pragma once

#include <pybind11/pybind11.h>

namespace hunt::python {

// Adds __reduce__ to the module's World and Snapshot classes (defined before the call).
void bind_pickling(pybind11::module_& m);

}  // namespace hunt::python
