#include <filesystem>
#include <iostream>

#include "apps/atomic_file.h"
#include "apps/commands.h"
#include "apps/episode.h"
#include "apps/summary.h"
#include "apps/trace_writer.h"
#include "core/world_loader.h"
#include "strategies/catalog.h"

namespace hunt {

WorldSpec load_world_for_run(const std::string& path, const std::vector<std::string>& sets,
                             const std::string& strategy, std::optional<uint64_t> seed) {
  std::vector<std::string> overrides = sets;
  // --strategy is an override like any other, so it gets the same validation.
  if (!strategy.empty()) overrides.push_back("team.strategy=" + strategy);
  WorldSpec spec = load_world_file(path, overrides, strategy_catalog());
  if (seed) spec.seed = *seed;
  return spec;
}

int run_command(const RunOptions& o) {
  const WorldSpec spec = load_world_for_run(o.world, o.sets, o.strategy, o.seed);
  const std::filesystem::path out = o.out.empty() ? std::filesystem::path("out") / spec.name
                                                  : std::filesystem::path(o.out);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec || !std::filesystem::is_directory(out))
    throw UsageError("--out " + out.string() + ": cannot create the output directory" +
                     (ec ? ": " + ec.message() : ""));

  const EpisodeColumns cols = episode_columns(spec);
  AtomicFile trace((out / "trace.csv").string());
  TraceWriter writer(trace, cols.team, cols.evader);
  const EpisodeResult r = run_episode(spec, &writer);
  const std::string summary = summary_json(spec, r, !o.reproducible);
  trace.commit();
  write_file_atomic((out / "summary.json").string(), summary);
  if (!o.quiet) std::cout << summary;
  return 0;
}

}  // namespace hunt
