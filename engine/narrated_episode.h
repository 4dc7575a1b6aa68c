// One episode judged against a narrative: run_episode with a RunLogRecorder chained beside
// the caller's recorder, then the narrative's verdict and summary block. What `hunt run` and
// `hunt batch` need once a world names its narrative (engine/narratives.h).
#pragma once

#include <string>

#include "engine/run_episode.h"
#include "engine/narratives.h"
#include "engine/run_log.h"

namespace hunt {

struct NarratedEpisode {
  EpisodeResult result;
  RunLog log;
  NarrativeResult narrative;
  SummaryBlock block;  // `narrative`
};

// Runs `spec` (its seed) with `next` (may be null) recording too, and judges the run against
// the narrative `name` (std::invalid_argument when unknown).
NarratedEpisode run_narrated_episode(const WorldSpec& spec, const std::string& name,
                                     Recorder* next);

// A world's `narrative:` key, checked wherever a world is loaded for running (hunt run,
// batch, check, probe): nothing when the world names none; InputError at the key
// (spec.narrative_at) when the name is unknown (listing the known ones) or the world lacks
// what the narrative names (fits()'s reason).
void check_world_narrative(const WorldSpec& spec);

// The verdict on a finished run: `log` from RunLogRecorder::finish, `result` the episode's.
NarratedEpisode narrate(const WorldSpec& spec, const std::string& name, RunLog log,
                        EpisodeResult result);

}  // namespace hunt
