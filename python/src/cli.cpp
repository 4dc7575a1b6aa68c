#include "python/src/cli.h"

#include <pybind11/stl.h>

#include <iostream>
#include <string>
#include <vector>

#include "apps/cli.h"
#include "output/interrupts.h"

namespace py = pybind11;

namespace hunt::python {

void bind_cli(py::module_& m) {
  m.def(
      "_cli",
      [](const std::vector<std::string>& args) {
        std::vector<std::string> argv = {"hunt"};
        argv.insert(argv.end(), args.begin(), args.end());
        std::vector<char*> p;
        for (auto& a : argv) p.push_back(a.data());
        p.push_back(nullptr);
        // The process is the command line's, as the binary's main() makes it: its signals
        // remove the live temporaries on the way out (python/hunt/cli.py gives SIGINT back its
        // default first, so Ctrl-C ends a command as it ends the binary's).
        install_cleanup_handlers();
        int status = 0;
        {
          py::gil_scoped_release nogil;  // a batch's worker threads take it for Python strategies
          status = hunt_main(static_cast<int>(argv.size()), p.data());
          std::cout.flush();
          std::cerr.flush();
        }
        return status;
      },
      py::arg("args"), "Runs `hunt ARGS...` in this process; returns its exit status.");
}

}  // namespace hunt::python
