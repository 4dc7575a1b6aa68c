// The papers' narrated runs as predicates over a RunLog, so a sweep over seeds can say how
// often the narrated sequence of events happens (docs/results-*.md: "how typical is the
// paper's story?"). Each narrative encodes what the paper tells, not what a shipped seed
// does; a run either tells the whole sequence (happened, `why` the sequence with its steps)
// or not (`why` the first condition that failed).
//
// Names (for a world key `narrative: NAME`):
//   bcsla-sim1  bcsla Simulation 1 (Fig. 5): search → surround → robot 4 fails during the
//               pursuit (the others in surround or predict, none in catch yet) → the
//               others keep besieging → catch → captured.
//   lilcs-sim1  lilcs Simulation 1 (Figs 1–2): robot 4 searches while 1–3 pursue; robot 3
//               loses the evader (predict) and pursues again; then all four pursue; captured.
//   lilcs-sim2  lilcs Simulation 2 (Fig. 3): robot 2 fails; robot 1 chases alone; robot 3
//               joins; robots 1 and 3 on the evader at the capture.
//   lilcs-sim3  lilcs Simulation 3 (Figs 4–5): the teleport makes every robot that had
//               the evader lose it (robot 3 among them); robot 3 re-finds it first, then
//               the others find it in turn; all are on it at the capture.
//   ddr-sim1    ddr Simulation 1: one alignment (step (i)), then approach sub-motions
//               only, goal reached.
//   ddr-sim2    ddr Simulation 2: the same with retreat sub-motions.
// State names are trace.csv's.
#pragma once

#include <string>
#include <vector>

#include "engine/run_log.h"
#include "hunt/strategy.h"
#include "hunt/world_spec.h"

namespace hunt {

struct NarrativeResult {
  bool happened = false;
  // happened: the sequence as it happened ("search from step 1 → surround at step 375 → …");
  // otherwise the first condition that failed ("robot 4 fails at step 420 while robots 1, 2
  // and 3 search").
  std::string why;
};

struct Narrative {
  std::string name;
  std::string source;  // where the paper narrates it
  std::string team;    // the team strategy the paper narrates (its states are the story's)
  // "" when `spec` has what the narrative names (its robots, a teleport event); otherwise
  // what is missing. For validating a world's `narrative:` key.
  std::string (*fits)(const WorldSpec& spec);
  // `team_block` is the team strategy's summary block (the DDR paper's `ddr`), or null.
  NarrativeResult (*judge)(const RunLog& log, const WorldSpec& spec,
                           const SummaryBlock* team_block);
};

// Every narrative, in the order above.
const std::vector<Narrative>& narratives();
// The narrative called `name`, or null.
const Narrative* find_narrative(const std::string& name);
std::vector<std::string> narrative_names();

// Judges `log` against the narrative `name`; std::invalid_argument for an unknown name.
NarrativeResult judge_narrative(const std::string& name, const RunLog& log, const WorldSpec& spec,
                                const SummaryBlock* team_block);

// summary.json's `narrative` block: `happened` (0/1) and the capture geometry of the last
// recorded step — `capture_robot_min_distance`, `capture_robot_max_distance` (centre to
// centre, over the robots not failed at the capture), `evader_wall_clearance`,
// `evader_obstacle_clearance` (surface gaps, see CaptureGeometry). Geometry facts are null
// when the evader is not captured, and the clearances when the world has no walls / no
// obstacles. They come from capture_facts (engine/capture_block.h), so they equal the
// `capture` block's robot_min_distance, robot_max_distance and clearances.
SummaryBlock narrative_block(const RunLog& log, const NarrativeResult& result);

}  // namespace hunt
