// hunt::write_run (include/hunt/episode.h): the outputs of `hunt run --out DIR` without frames.
#include <filesystem>
#include <string>

#include "core/world_writer.h"
#include "hunt/episode.h"
#include "hunt/registry.h"
#include "sim/atomic_file.h"
#include "sim/episode.h"
#include "sim/episode_parts.h"
#include "sim/made_dirs.h"
#include "sim/output_lock.h"
#include "sim/output_path.h"
#include "sim/temp_names.h"
#include "sim/trace_budget.h"
#include "sim/trace_writer.h"
#include "sim/usage_error.h"

namespace hunt {

void write_run(const WorldSpec& spec, const std::string& dir, bool with_timing) {
  const std::filesystem::path out(dir);
  // The trace's size is bounded before anything is made (as hunt run does).
  const EpisodeColumns cols = episode_columns(spec);
  const uint64_t trace_limit = check_trace_fits(
      trace_size_bound(spec, cols.team.size(), cols.evader.size(), false), free_bytes(out.string()), out.string());
  MadeDirs made(out);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec || !std::filesystem::is_directory(out))
    throw UsageError(out.string() + ": cannot create the output directory" + (ec ? ": " + ec.message() : ""));
  const OutputLock lock = OutputLock::acquire(out.string());
  remove_stale_temps(lock);

  AtomicFile trace(output_child(out, "trace.csv", "output").string());
  TraceWriter writer(trace, cols.team, cols.evader, false);
  writer.set_byte_limit(trace_limit);
  Episode episode(spec);
  episode.parts().world.disable_snapshots();  // nobody snapshots it: memory stays flat in long runs
  episode.set_recorder(&writer);
  episode.run();

  AtomicFile world(output_child(out, "world.yaml", "output").string());
  world.write(world_to_yaml(spec, &strategy_catalog()));
  AtomicFile summary(output_child(out, "summary.json", "output").string());
  summary.write(episode.summary_json(with_timing));
  trace.finish();
  world.finish();
  summary.finish();
  // summary.json last: a directory with a new summary has the new trace and world beside it.
  trace.commit();
  world.commit();
  summary.commit();
  made.keep();
}

}  // namespace hunt
