// summary.json: the episode's result as `hunt run` writes it (README.md).
#pragma once

#include <string>

#include "hunt/episode_result.h"
#include "hunt/world_spec.h"

namespace hunt {

// with_timing = false writes "wall_seconds": null, so two runs are byte-identical
// (hunt run --reproducible); the wall time is the only non-deterministic field.
std::string summary_json(const WorldSpec& spec, const EpisodeResult& r, bool with_timing);

}  // namespace hunt
