// Where `hunt figures` finds the shipped worlds (and the sweeps beside them) when --worlds is
// not given: $HUNT_WORLDS; the installed ones beside an installed hunt (PREFIX/bin/hunt →
// PREFIX/share/hunt/worlds); or, for a hunt still in the build tree it was built in, that tree's
// source worlds/. Never a worlds/ folder come across in the current directory or above the
// binary: those can be anyone's.
#pragma once

#include <filesystem>

namespace hunt::figures {

// Empty when none of them is there.
std::filesystem::path default_worlds();

}  // namespace hunt::figures
