// hunt.run and hunt.batch (python/hunt/runs.py wraps them): one episode, optionally written
// as `hunt run --out DIR` writes it, and a sweep run as `hunt batch` runs it, in this process
// (so that strategies registered from Python are known to its episodes).
#pragma once

#include <pybind11/pybind11.h>

namespace hunt::python {

void bind_runs(pybind11::module_& m);

}  // namespace hunt::python
