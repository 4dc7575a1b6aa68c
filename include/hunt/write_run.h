// One run written as `hunt run --out DIR` writes it (the recording layer, hunt::recording).
#pragma once

#include <string>

#include "hunt/world_spec.h"

namespace hunt {

// Runs spec with spec.seed and writes summary.json, trace.csv and world.yaml into `dir` as
// `hunt run --out dir` does: the directories made as needed, under the directory's lock, each
// file complete before any replaces the earlier one. Throws UsageError (a std::runtime_error)
// for an unusable directory or a trace that would not fit.
void write_run(const WorldSpec& spec, const std::string& dir, bool with_timing);

}  // namespace hunt
