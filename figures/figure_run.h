// A shipped world run in-process for figures: every recorded step as a scene frame plus the
// strategies' extra trace columns, so a figure can draw snapshots (draw_scene) and time series
// (state variations, L, u1…) from one run. Runs are cached per (world file, overrides) for the
// life of the process, since several figures (ddr-fig8…16) plot the same run.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "engine/run_episode.h"
#include "figures/figure.h"
#include "render/scene.h"

namespace hunt::figures {

struct FigureStep {
  render::SceneFrame frame;                // robots in world-file order, then the evader
  std::vector<std::vector<double>> extra;  // per agent like frame.agents; one value per column
};

struct FigureRun {
  WorldSpec spec;
  EpisodeResult result;
  std::vector<std::string> columns;  // the team strategy's extra columns, then the evader's
  std::vector<FigureStep> steps;     // step 0, every `every`-th step, and the last step

  // Index of an extra column; throws std::runtime_error naming the missing column.
  int column(const std::string& name) const;
  // The column's value for agent index `agent` (frame.agents order) at every kept step, as
  // (time, value); NaN values are kept (they break a plot's line).
  std::vector<Vec2> series(const std::string& name, int agent) const;
  // The first kept step at or after `step` (the last one if none).
  const FigureStep& at_step(int step) const;
};

// Runs `spec` (seed spec.seed) keeping every `every`-th step (1 = all).
FigureRun run_for_figure(const WorldSpec& spec, int every = 1);

// A shipped world (worlds/FILE with `overrides`, as --set takes them) run once per process.
const FigureRun& shipped_run(const Context& ctx, const std::string& file,
                             const std::vector<std::string>& overrides = {}, int every = 1);

}  // namespace hunt::figures
