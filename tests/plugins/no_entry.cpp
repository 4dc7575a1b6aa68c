// A test plugin that is a shared library but no hunt plugin: it registers in a function nobody
// calls and exports no HUNT_PLUGIN entry point.
#include <hunt/hunt.h>

extern "C" int not_a_hunt_plugin() { return 1; }
