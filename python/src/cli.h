// `python3 -m hunt [--import MODULE]... COMMAND ...` (python/hunt/cli.py): the command line's
// own entry point (apps/cli.h) called in this process, so that the strategies the imported
// modules registered are known to every command, with the binary's options, outputs and exit
// statuses.
#pragma once

#include <pybind11/pybind11.h>

namespace hunt::python {

void bind_cli(pybind11::module_& m);

}  // namespace hunt::python
