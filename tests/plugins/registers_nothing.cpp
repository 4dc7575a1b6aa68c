// A test plugin whose registration registers nothing.
#include <hunt/plugin.h>

namespace {
void register_nothing() {}
}  // namespace

HUNT_PLUGIN(register_nothing)
