// An episode's state as numpy arrays: positions (agents × 2) and headings (radians), robots in
// file order, then the evader. Shared by hunt.Simulation and ParallelEnv.
#pragma once

#include <pybind11/numpy.h>

#include "hunt/sim_state.h"

namespace hunt::python {

pybind11::array_t<double> positions_array(const SimState& s);
pybind11::array_t<double> headings_array(const SimState& s);

}  // namespace hunt::python
