#include "apps/cli.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "apps/batch.h"
#include "apps/commands.h"
#include "core/world_loader.h"

namespace hunt {

int hunt_main(int argc, char** argv) {
  CLI::App app{"hunt — cooperative multi-robot hunting and pursuit–evasion simulator"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "hunt 0.1.0");

  RunOptions run;
  auto* run_cmd = app.add_subcommand("run", "Run one episode; writes DIR/summary.json and DIR/trace.csv");
  run_cmd->add_option("world", run.world, "World file (YAML)")->required();
  run_cmd->add_option("--seed", run.seed, "RNG seed (overrides the world's `seed`)");
  run_cmd->add_option("--strategy", run.strategy, "Team strategy (overrides team.strategy)");
  run_cmd->add_option("--set", run.sets, "Override a key: --set team.params.r_s=2.5 (repeatable)")
      ->take_last()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  run_cmd->add_option("--out", run.out, "Output directory (default: out/<world name>)");
  run_cmd->add_flag("--quiet,-q", run.quiet, "Print nothing on success");
  run_cmd->add_flag("--reproducible", run.reproducible,
                    "Write wall_seconds as null so repeated runs are byte-identical");

  CheckOptions check;
  auto* check_cmd = app.add_subcommand("check", "Validate a world file and print what it describes");
  check_cmd->add_option("world", check.world, "World file (YAML)")->required();
  check_cmd->add_option("--set", check.sets, "Override a key (repeatable)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  check_cmd->add_flag("--resolved", check.resolved,
                      "Print the world as YAML with every default made explicit");

  BatchOptions batch;
  std::string shard;
  auto* batch_cmd = app.add_subcommand(
      "batch", "Run many episodes from a sweep file in parallel; results.csv and aggregate.csv");
  batch_cmd->add_option("sweep", batch.sweep, "Sweep file (YAML)");
  batch_cmd->add_option("--out", batch.out, "Output directory (default: out/<sweep name>)");
  batch_cmd->add_option("--jobs,-j", batch.jobs, "Threads (default: all cores)")->check(CLI::PositiveNumber);
  batch_cmd->add_option("--shard", shard, "Run only slice I of N disjoint slices: I/N, 0 <= I < N");
  batch_cmd->add_flag("--resume", batch.resume, "Skip the episodes already in DIR/results.csv");
  batch_cmd->add_flag("--quiet,-q", batch.quiet, "No progress output");
  batch_cmd->add_flag("--reproducible", batch.reproducible,
                      "Leave wall_seconds empty so results compare byte for byte");
  batch_cmd->add_flag("--traces", batch.traces, "Also write DIR/traces/p<point>_s<seed>/ per episode");
  batch_cmd->add_option("--merge", batch.merge, "Combine the results of shard directories into --out")
      ->expected(1, -1);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help / version / the error
    return code == 0 ? 0 : 2;
  }

  try {
    if (*run_cmd) return run_command(run);
    if (*check_cmd) return check_command(check);
    if (*batch_cmd) {
      if (!shard.empty()) parse_shard(shard, batch.shard_index, batch.shard_count);
      if (batch.merge.empty() && batch.sweep.empty()) throw UsageError("batch: a SWEEP file (or --merge DIR...) is required");
      if (!batch.merge.empty() && !batch.sweep.empty()) throw UsageError("batch: --merge combines directories; give no SWEEP");
      batch.progress_tty = ::isatty(2) != 0;
      return batch_command(batch);
    }
  } catch (const InputError& e) {
    std::cerr << "hunt: error: " << e.what() << "\n";
    return 2;
  } catch (const UsageError& e) {
    std::cerr << "hunt: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "hunt: internal error: " << e.what() << "\n";
    return 1;
  }
  return 2;
}

}  // namespace hunt
