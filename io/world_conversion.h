// A world file's tree (after its overrides and a draw's patches) read into a WorldSpec: the
// conversion checks the syntax (keys, types, shapes of lists) as it goes, then check_world
// checks the content (engine/world_checks.h) and each problem is reported at the file:line:col
// where its value is written. Of several problems, the reader reports the one it would have met
// first checking each part as it read it: a syntax error after a problem of a part read before
// comes second. Internal to io/.
#pragma once

#include "hunt/world_spec.h"
#include "io/located_value.h"

namespace hunt {

// Throws InputError. Polygons are made counter-clockwise and events sorted by tick (stably)
// once the world is checked, so the checks name the points and events as the file lists them.
WorldSpec read_world(const Ctx& ctx, const Val& root);

}  // namespace hunt
