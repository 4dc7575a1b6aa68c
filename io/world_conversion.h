// A world file's tree (after its overrides and a draw's patches) converted to a WorldSpec: every
// key checked, every value converted and checked at its file:line:col. Internal to io/.
#pragma once

#include "hunt/world_spec.h"
#include "io/located_value.h"

namespace hunt {

WorldSpec convert(const Ctx& ctx, const Val& root);

}  // namespace hunt
