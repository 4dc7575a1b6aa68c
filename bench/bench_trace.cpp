// What writing trace.csv costs a run: the whole episode of worlds/bcsla_sim2_env1.yaml (4000
// ticks, as `hunt run` runs it) with the trace writer as its recorder (BM_TraceShare/1) and with
// none (BM_TraceShare/0); main.cpp prints the trace's share of the run's CPU time,
// (t1 − t0) / t1. The rows go to a temporary file that is never committed.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <optional>
#include <string>

#include "engine/run_episode.h"
#include "hunt/world_loader.h"
#include "output/atomic_file.h"
#include "recording/trace_writer.h"
#include "strategies/catalog.h"

namespace {

namespace fs = std::filesystem;

void BM_TraceShare(benchmark::State& state) {
  const bool trace = state.range(0) != 0;
  const hunt::WorldSpec spec = hunt::load_world_file(
      std::string(HUNT_SOURCE_DIR) + "/worlds/bcsla_sim2_env1.yaml", {}, hunt::strategy_catalog());
  const hunt::EpisodeColumns cols = hunt::episode_columns(spec);
  const std::string path =
      (fs::temp_directory_path() / ("hunt-bench-trace-" + std::to_string(::getpid()) + ".csv"))
          .string();
  long steps = 0;
  for (auto _ : state) {
    std::optional<hunt::AtomicFile> file;
    std::optional<hunt::TraceWriter> writer;
    if (trace) {
      file.emplace(path);
      writer.emplace(*file, cols.team, cols.evader);
    }
    const hunt::EpisodeResult r = hunt::run_episode(spec, trace ? &*writer : nullptr);
    steps += r.steps;
    if (trace) file->finish();  // the bytes reach the file; the destructor removes it
  }
  state.counters["steps"] = static_cast<double>(steps) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_TraceShare)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
