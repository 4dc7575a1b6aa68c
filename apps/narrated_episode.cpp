#include "apps/narrated_episode.h"

#include <stdexcept>
#include <utility>

#include "apps/chain_recorder.h"

namespace hunt {

NarratedEpisode narrate(const WorldSpec& spec, const std::string& name, RunLog log, EpisodeResult result) {
  NarratedEpisode e;
  e.result = std::move(result);
  e.log = std::move(log);
  e.narrative = judge_narrative(name, e.log, spec, e.result.block ? &*e.result.block : nullptr);
  e.block = narrative_block(e.log, e.narrative);
  return e;
}

NarratedEpisode run_narrated_episode(const WorldSpec& spec, const std::string& name, Recorder* next) {
  if (!find_narrative(name)) throw std::invalid_argument("unknown narrative '" + name + "'");  // before the run
  RunLogRecorder log;
  ChainRecorder chain(next, &log);
  EpisodeResult r = run_episode(spec, &chain);
  RunLog l = log.finish(r.outcome, r.capture_step);
  return narrate(spec, name, std::move(l), std::move(r));
}

}  // namespace hunt
