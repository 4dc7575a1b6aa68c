// hunt batch throughput: one slice of the Fig. 7 sweep (environment 2) with --jobs 1 and
// --jobs 2, in episodes/s; main.cpp prints the speed-up. The same slice each time, so the
// two runs do the same episodes.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "experiments/batch.h"

namespace {

namespace fs = std::filesystem;

void BM_Fig7Batch(benchmark::State& state) {
  const int jobs = static_cast<int>(state.range(0));
  const int shards = 4;  // 1/4 of 560 episodes: 140 episodes
  size_t episodes = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const fs::path out =
        fs::temp_directory_path() / ("hunt-bench-batch-" + std::to_string(::getpid()));
    fs::remove_all(out);
    hunt::BatchOptions o;
    o.sweep = std::string(HUNT_SOURCE_DIR) + "/sweeps/bcsla_fig7_env2.yaml";
    o.out = out.string();
    o.jobs = jobs;
    o.shard_index = 0;
    o.shard_count = shards;
    o.quiet = true;
    o.reproducible = true;
    state.ResumeTiming();
    if (hunt::batch_command(o) != 0) state.SkipWithError("hunt batch failed");
    state.PauseTiming();
    episodes += (560 + shards - 1) / shards;
    fs::remove_all(out);
    state.ResumeTiming();
  }
  state.counters["episodes_per_s"] =
      benchmark::Counter(static_cast<double>(episodes), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Fig7Batch)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace
