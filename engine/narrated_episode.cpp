#include "engine/narrated_episode.h"
#include "engine/did_you_mean.h"

#include <stdexcept>
#include <utility>

#include "engine/chain_recorder.h"
#include "hunt/errors.h"

namespace hunt {

void check_world_narrative(const WorldSpec& spec) {
  if (spec.narrative.empty()) return;
  const KeyLocation& at = spec.narrative_at;
  const Narrative* n = find_narrative(spec.narrative);
  if (!n) {
    const std::vector<std::string> names = narrative_names();
    std::string known;
    for (const std::string& k : names) known += (known.empty() ? "" : ", ") + k;
    const std::string near = did_you_mean(spec.narrative, names);
    throw InputError(at.file, at.line, at.col, "narrative",
                     "unknown narrative '" + spec.narrative + "'" +
                         (near.empty() ? "" : ", did you mean '" + near + "'?") +
                         " (known: " + known + ")");
  }
  if (const std::string lack = n->fits(spec); !lack.empty())
    throw InputError(
        at.file, at.line, at.col, "narrative",
        "narrative '" + n->name + "' (" + n->source + ") does not fit this world: " + lack);
  // The loader refuses a world file pairing it with another team, and leaves it out when an
  // override replaces the team; a world built in code is held to the same.
  if (spec.team.name != n->team)
    throw InputError(at.file, at.line, at.col, "narrative",
                     "narrative '" + n->name + "' (" + n->source + ") tells of a " + n->team +
                         " team, and this world's team is " + spec.team.name +
                         ": its runs could never tell it");
}

NarratedEpisode narrate(const WorldSpec& spec, const std::string& name, RunLog log,
                        EpisodeResult result) {
  NarratedEpisode e;
  e.result = std::move(result);
  e.log = std::move(log);
  e.narrative = judge_narrative(name, e.log, spec, e.result.block ? &*e.result.block : nullptr);
  e.block = narrative_block(e.log, e.narrative);
  return e;
}

NarratedEpisode run_narrated_episode(const WorldSpec& spec, const std::string& name,
                                     Recorder* next) {
  if (!find_narrative(name))
    throw std::invalid_argument("unknown narrative '" + name + "'");  // before the run
  RunLogRecorder log;
  ChainRecorder chain(next, &log);
  EpisodeResult r = run_episode(spec, &chain);
  RunLog l = log.finish(spec, r.outcome, r.capture_step);
  return narrate(spec, name, std::move(l), std::move(r));
}

}  // namespace hunt
