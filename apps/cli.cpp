#include "apps/cli.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "experiments/batch.h"
#include "apps/commands.h"
#include "output/byte_budget.h"
#include "hunt/plugin_loader.h"
#include "hunt/version.h"
#include "output/interrupts.h"
#include "hunt/world_loader.h"
#include "render/text.h"

namespace hunt {

namespace {

// --seed: a decimal integer 0..2^64-1. CLI11 alone would read "-1" as 2^64-1 (a silently
// different seed); anything but digits that fit is refused (exit 2).
const CLI::Validator kSeedValidator(
    [](std::string& s) -> std::string {
      uint64_t v = 0;
      const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
      if (s.empty() || !std::isdigit(static_cast<unsigned char>(s[0])) || r.ec != std::errc() ||
          r.ptr != s.data() + s.size())
        return "seed " + s + ": expected a whole number from 0 to 18446744073709551615";
      return {};
    },
    "SEED");

// --max-bytes SIZE (output/byte_budget.h): bytes with an optional K, M, G or T; stored in `to`.
CLI::Option* add_max_bytes(CLI::App* c, std::optional<uint64_t>& to, const std::string& what) {
  return c
      ->add_option_function<std::string>(
          "--max-bytes",
          [&to](const std::string& s) {
            try {
              to = parse_byte_size(s);
            } catch (const std::invalid_argument& e) {
              throw CLI::ValidationError(e.what());
            }
          },
          "At most SIZE bytes for " + what +
              " together (K, M, G, T: powers of 1024; default and at most: the output directory's "
              "free "
              "space); a write past it stops the command, exit 2, the earlier outputs kept")
      ->type_name("SIZE");
}

// Every environment variable hunt reads (grep getenv), with the subcommands that read it:
// listed in `hunt --help` and in the --help of each of those subcommands.
struct EnvVar {
  std::string name, what;
  std::vector<std::string> commands;
};

const std::vector<EnvVar>& env_vars() {
  static const std::vector<EnvVar> vars = {
      {"HUNT_PLUGINS",
       "plugins to load before the command runs, colon-separated paths (before --plugin)",
       {"run", "render", "figures", "check", "probe", "batch", "stats", "view"}},
      {"HUNT_WORLDS",
       "the shipped worlds' directory when --worlds is not given (tried before the "
       "installed share/hunt/worlds)",
       {"figures"}},
      {"HUNT_FONT_DIR",
       std::string("the directory of DejaVuSans.ttf, the font of text in pictures (default ") +
           render::builtin_font_dir() + ")",
       {"run", "render", "view", "figures"}},
      {"HUNT_RENDER_STATS",
       "when set, print each OpenGL render's instance and draw counts per primitive kind on stderr",
       {"run", "render", "figures"}},
      {"PATH", "where --video looks for ffmpeg", {"run", "render"}},
  };
  return vars;
}

// "Environment:" and one line per variable `command` reads (every variable for "").
std::string env_footer(const std::string& command) {
  std::string f;
  for (const auto& v : env_vars()) {
    const bool reads = command.empty() ||
                       std::find(v.commands.begin(), v.commands.end(), command) != v.commands.end();
    if (!reads) continue;
    std::string line = "  " + v.name;
    line += std::string(line.size() < 21 ? 21 - line.size() : 1, ' ') + v.what;
    if (command.empty()) {
      line += " (read by ";
      for (size_t i = 0; i < v.commands.size(); ++i) line += (i ? ", " : "") + v.commands[i];
      line += ")";
    }
    f += line + "\n";
  }
  return f.empty() ? f : "Environment:\n" + f;
}

}  // namespace

void load_command_plugins(const char* env, const std::vector<std::string>& given) {
  const std::string list = env ? env : "";
  for (size_t start = 0; start <= list.size();) {
    size_t end = list.find(':', start);
    if (end == std::string::npos) end = list.size();
    const std::string path = list.substr(start, end - start);
    if (!path.empty()) try {
        load_plugin(path);
      } catch (const PluginError& e) {
        throw UsageError("HUNT_PLUGINS entry " + path + ": " + e.reason());
      }
    start = end + 1;
  }
  for (const auto& path : given) try {
      load_plugin(path);
    } catch (const PluginError& e) {
      throw UsageError("--plugin " + path + ": " + e.reason());
    }
}

int hunt_main(int argc, char** argv) {
  CLI::App app{"hunt — cooperative multi-robot hunting and pursuit–evasion simulator"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "hunt " HUNT_VERSION);
  // Before any subcommand or after it (fallthrough): `hunt --plugin P run W` = `hunt run W --plugin
  // P`.
  std::vector<std::string> plugins;
  app.add_option("--plugin", plugins,
                 "Load a plugin (a shared library registering strategies, include/hunt/plugin.h) "
                 "before the command runs; repeatable, after those of HUNT_PLUGINS")
      ->type_name("PATH")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.fallthrough();

  RunOptions run;
  auto* run_cmd =
      app.add_subcommand("run", "Run one episode; writes DIR/summary.json and DIR/trace.csv");
  run_cmd->add_option("world", run.world, "World file (YAML)")->required();
  run_cmd->add_option("--seed", run.seed, "RNG seed (overrides the world's `seed`)")
      ->check(kSeedValidator);
  run_cmd->add_option("--strategy", run.strategy, "Team strategy (overrides team.strategy)");
  run_cmd->add_option("--set", run.sets, "Override a key: --set team.params.r_s=2.5 (repeatable)")
      ->take_last()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  run_cmd->add_option("--out", run.out, "Output directory (default: out/<world name>)");
  auto* run_quiet = run_cmd->add_flag("--quiet,-q", run.quiet,
                                      "Print nothing on success (default: one line, the outcome, "
                                      "the steps and where the files are)");
  run_cmd->add_flag("--json", run.json, "Print summary.json on stdout instead of the one line")
      ->excludes(run_quiet);
  run_cmd->add_flag("--reproducible", run.reproducible,
                    "Write wall_seconds as null so repeated runs are byte-identical");
  run_cmd->add_flag("--trace-sensors", run.trace_sensors,
                    "Append s0..s8 to every trace.csv row: the nine sector readings of that agent "
                    "at that row's positions (centre to the nearest surface; the sensing range "
                    "when nothing is seen), as `hunt probe --step K` prints them");
  run_cmd->add_flag("--no-trace", run.no_trace,
                    "Write no trace.csv (an earlier one in DIR is removed): summary.json and "
                    "world.yaml only, for runs whose steps nobody reads (hunt render and hunt "
                    "view need the trace)");
  auto add_frame_options = [](CLI::App* c, FrameCliOptions& f) {
    c->add_option("--every", f.every, "Draw every K-th step (and always the last)");
    c->add_option("--size", f.size, "Frame size WIDTHxHEIGHT (default 800x800)");
    c->add_option("--overlay", f.overlay,
                  "Debug overlays: sensors,ideal,circles,leader,fan,trails,rod | all | none "
                  "(default trails,leader)");
    c->add_flag("--video", f.video, "Also encode DIR/frames.mp4 (needs ffmpeg on PATH)");
  };
  add_max_bytes(run_cmd, run.max_bytes,
                "this run's trace.csv, frames, video, world.yaml and summary.json");
  run_cmd->add_flag("--frames", run.frames.frames,
                    "Write DIR/frames/frame_NNNNNN.png (NNNNNN: the step) while the run goes");
  add_frame_options(run_cmd, run.frames);

  RenderOptions render;
  auto* render_cmd = app.add_subcommand(
      "render", "Frames of an earlier run from DIR/trace.csv and DIR/world.yaml");
  render_cmd->add_option("dir", render.dir, "Output directory of a `hunt run`")->required();
  render_cmd->add_option("--out", render.out, "Frames directory (default DIR/frames)");
  render_cmd->add_flag("--quiet,-q", render.quiet, "Print nothing on success");
  add_frame_options(render_cmd, render.frames);
  add_max_bytes(render_cmd, render.max_bytes, "the frames and the video");

  FiguresOptions figures;
  auto* figures_cmd = app.add_subcommand(
      "figures", "Reproduce the papers' figures as DIR/ID.png, DIR/ID.svg and DIR/index.html");
  figures_cmd->add_option("--out", figures.out, "Output directory (default out/figures)");
  figures_cmd->add_option("--only", figures.only, "Only these figures: ID[,ID]...");
  figures_cmd->add_flag("--list", figures.list, "Print the figure ids and captions, write nothing");
  figures_cmd->add_option(
      "--worlds", figures.worlds,
      "Directory of the shipped worlds (default: $HUNT_WORLDS, else share/hunt/worlds beside an "
      "installed binary, or the source tree's worlds/ for a binary in its build tree)");
  figures_cmd->add_option("--sweeps", figures.sweeps,
                          "Directory of the shipped sweeps (default: sweeps/ beside the worlds)");
  figures_cmd->add_option(
      "--results", figures.results,
      "Sweep results for bcsla-fig7a/b, DIR/<sweep name>/ as `hunt batch SWEEP --out "
      "DIR/<sweep name>` writes them (default OUT/batch); missing episodes are run "
      "there first, resumably, saying so on stderr");
  figures_cmd
      ->add_option("-j,--jobs", figures.jobs,
                   "Threads for sweep episodes still to run (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  figures_cmd->add_flag("-q,--quiet", figures.quiet, "No sweep progress on stderr");

  CheckOptions check;
  auto* check_cmd =
      app.add_subcommand("check", "Validate a world file and print what it describes");
  check_cmd->add_option("world", check.world, "World file (YAML)")->required();
  check_cmd
      ->add_option(
          "--seed", check.seed,
          "The world of this seed, its randomize entries drawn, as `hunt run --seed` runs it "
          "(without: the world as written, its entries listed)")
      ->check(kSeedValidator);
  check_cmd->add_option("--strategy", check.strategy, "Team strategy (overrides team.strategy)");
  check_cmd->add_option("--set", check.sets, "Override a key (repeatable)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  check_cmd->add_flag("--resolved", check.resolved,
                      "Print the world as YAML with every default made explicit");

  ProbeOptions probe;
  auto* probe_cmd = app.add_subcommand(
      "probe", "Print every agent's nine sector readings at one step as CSV (writes nothing)");
  probe_cmd->add_option("world", probe.world, "World file (YAML)")->required();
  probe_cmd->add_option("--seed", probe.seed, "RNG seed (overrides the world's `seed`)")
      ->check(kSeedValidator);
  probe_cmd->add_option("--strategy", probe.strategy, "Team strategy (overrides team.strategy)");
  probe_cmd
      ->add_option("--set", probe.sets,
                   "Override a key: --set robots[0].pose=[0,0,90] (repeatable)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  probe_cmd->add_option(
      "--step", probe.step,
      "Readings after K ticks of the world's strategies (default 0: the initial "
      "state; an episode that ends first gives its last step, with a note on stderr)");
  probe_cmd->footer(
      "Output (stdout), one row per agent, the robots by ascending id, then the evader:\n"
      "  agent,s0..s8,h0..h8,x,y,heading_deg,sees_evader\n"
      "s0..s8: distance from the agent's centre to the nearest surface seen in each 40-degree\n"
      "sector (sector 0 starts at the reverse of the heading, anticlockwise, so sector 4 is\n"
      "centred on the heading); the sensing range when nothing is within it.\n"
      "h0..h8: what was seen: robot:ID, evader, obstacle:INDEX, wall:INDEX, or empty.\n"
      "sees_evader: 1/0 for robots (range and line of sight), empty for the evader.\n");

  BatchOptions batch;
  std::string shard;
  auto* batch_cmd = app.add_subcommand(
      "batch", "Run many episodes from a sweep file in parallel; results.csv and aggregate.csv");
  batch_cmd->add_option("sweep", batch.sweep, "Sweep file (YAML)");
  batch_cmd->add_option("--out", batch.out, "Output directory (default: out/<sweep name>)");
  batch_cmd->add_option("--jobs,-j", batch.jobs, "Threads (default: all cores)")
      ->check(CLI::PositiveNumber);
  batch_cmd->add_option("--shard", shard, "Run only slice I of N disjoint slices: I/N, 0 <= I < N");
  batch_cmd->add_flag("--resume", batch.resume, "Skip the episodes already in DIR/results.csv");
  batch_cmd->add_flag("--quiet,-q", batch.quiet, "No progress output");
  batch_cmd->add_flag("--reproducible", batch.reproducible,
                      "Leave wall_seconds empty so results compare byte for byte");
  batch_cmd->add_flag("--dry-run", batch.dry_run,
                      "Validate every grid point and print the plan; run and write nothing");
  batch_cmd->add_flag("--traces", batch.traces,
                      "Also write DIR/traces/p<point>_s<seed>/ per episode");
  add_max_bytes(batch_cmd, batch.max_bytes, "the episodes' traces (--traces)");
  batch_cmd
      ->add_option("--merge", batch.merge, "Combine the results of shard directories into --out")
      ->expected(1, -1);
  batch_cmd->add_flag("--allow-partial", batch.allow_partial,
                      "--merge: combine an incomplete set of shards");

  StatsOptions stats;
  auto* stats_cmd = app.add_subcommand(
      "stats",
      "Censoring-aware and paired statistics of a batch: rewrites DIR/aggregate.csv from "
      "DIR/results.csv; --paired writes DIR/paired.csv");
  stats_cmd->add_option("dir", stats.dir, "Output directory of a `hunt batch` (or of --merge)")
      ->required();
  stats_cmd->add_option(
      "--paired", stats.paired,
      "KEY=A,B: match the episodes of A and B on seed at every combination of the "
      "other swept keys, e.g. team.strategy=bcsla,dsla");
  stats_cmd
      ->add_option(
          "--table", stats.table,
          "Also print the tables on stdout as Markdown: md (the grid points, then the paired "
          "table with --paired), md-paired (the paired table only) or md-facts (a row per "
          "recorded fact, a column per grid point or --by group: its mean over the runs)")
      ->check(CLI::IsMember({"md", "md-paired", "md-facts"}));
  stats_cmd->add_flag(
      "--facts", stats.facts,
      "With --table: also each recorded fact's mean per row (over the runs that have it)");
  stats_cmd->add_flag("--facts-max", stats.facts_max,
                      "With --table: also each recorded fact's maximum per row");
  stats_cmd
      ->add_option("--below", stats.below,
                   "With --table: also count the runs whose recorded FACT is below X, per row "
                   "(\"k of m\", m the runs that have the fact): FACT=X, comma-separated, "
                   "repeatable")
      ->delimiter(',')
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  stats_cmd
      ->add_option("--digits", stats.digits,
                   "Significant digits of the facts in the tables (default 4)")
      ->check(CLI::Range(1, 17));
  stats_cmd
      ->add_option(
          "--by", stats.by,
          "With --table: one row per combination of these swept keys (comma-separated), pooling "
          "every grid point that agrees on them (n = all their runs); aggregate.csv stays per "
          "point")
      ->delimiter(',');
  stats_cmd->add_flag("--quiet,-q", stats.quiet,
                      "No closing note (collapse warnings are still printed)");
  stats_cmd->footer(
      "Per grid point, n = runs (its episodes, one per seed); a success is captured or "
      "goal_reached,\n"
      "every other outcome is censored at its steps (the run ended without a success by then).\n"
      "  distinct             different results.csv fingerprints among the n runs (empty without\n"
      "                       that column); fewer than n is warned about on stderr\n"
      "  km_median_steps      Kaplan-Meier median time to success over all n runs: the first step\n"
      "                       where the estimated chance of no success yet is <= 0.5; empty if "
      "never\n"
      "  km_median_ci95_*     its 95% interval (Brookmeyer-Crowley; Greenwood variance, log-log\n"
      "                       scale); an empty bound is not reached within the data\n"
      "  rmst_steps           restricted mean steps: the mean over all n runs, a censored run "
      "counted\n"
      "                       at its steps (at most max_steps)\n"
      "  rmst_ci95_*          its 95% interval: mean +- 1.96 s/sqrt(n), clipped to the runs' "
      "range\n"
      "  never_found          runs in which no robot ever saw the evader (first_seen empty), and\n"
      "                       never_found_share, that over n\n"
      "paired.csv, per combination of the other keys, n = pairs (seeds run with both A and B):\n"
      "  both_captured        pairs where both succeeded; median_diff_steps, a_faster, b_faster "
      "and\n"
      "                       ties are over these\n"
      "  sign_p               exact two-sided sign test of a_faster against b_faster, ties "
      "dropped\n"
      "                       (n = a_faster + b_faster)\n"
      "  a_only, b_only       pairs where only A (only B) succeeded\n"
      "  mcnemar_p            exact McNemar test: two-sided binomial test of a_only against "
      "b_only\n"
      "                       (n = a_only + b_only, the discordant pairs)\n"
      "A p-value is 1 when there is nothing to test.\n");

  ViewOptions view;
  auto* view_cmd = app.add_subcommand(
      "view",
      "Write DIR/view.html: a self-contained page to step through a run in a browser "
      "(or, on a batch directory, its aggregate table and plots, and its episodes' pages)");
  view_cmd->add_option("dir", view.dir, "Output directory of a `hunt run` (or of a `hunt batch`)")
      ->required();
  view_cmd->add_option("--out", view.out, "The page (default DIR/view.html)");
  view_cmd->add_option("--size", view.size, "Scene size WIDTHxHEIGHT in px (default 800x800)");
  view_cmd->add_option("--overlay", view.overlay,
                       "Overlays the page can toggle: trails,leader,ideal,sensors,rod | all | none "
                       "(default: all five, trails and leader on at first)");
  view_cmd->add_option(
      "--every", view.every,
      "Keep every K-th step and the last (default: every step, or fewer past 10000 steps)");
  view_cmd->add_flag("--no-episodes", view.no_episodes, "Batch: write only the batch page");
  view_cmd->add_flag("--quiet,-q", view.quiet, "Print nothing on success");

  app.footer(env_footer(""));
  for (CLI::App* c : app.get_subcommands({}))
    if (const std::string f = env_footer(c->get_name()); !f.empty())
      c->footer(c->get_footer().empty() ? f : c->get_footer() + "\n" + f);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help / version / the error
    return code == 0 ? 0 : 2;
  }

  try {
    load_command_plugins(std::getenv("HUNT_PLUGINS"), plugins);
    if (*run_cmd) {
      if (!run.frames.frames)
        for (const char* o : {"--every", "--size", "--overlay", "--video"})
          if (run_cmd->count(o) > 0) throw UsageError(std::string(o) + " needs --frames");
      return run_command(run);
    }
    if (*check_cmd) return check_command(check);
    if (*probe_cmd) return probe_command(probe, std::cout, std::cerr);
    if (*render_cmd) return render_command(render);
    if (*figures_cmd) return figures_command(figures);
    if (*view_cmd) return view_command(view, std::cout, std::cerr);
    if (*stats_cmd) return stats_command(stats, std::cout, std::cerr);
    if (*batch_cmd) {
      if (!shard.empty()) parse_shard(shard, batch.shard_index, batch.shard_count);
      if (batch.merge.empty() && batch.sweep.empty())
        throw UsageError("batch: a SWEEP file (or --merge DIR...) is required");
      if (!batch.merge.empty() && !batch.sweep.empty())
        throw UsageError("batch: --merge combines directories; give no SWEEP");
      if (batch.max_bytes && !batch.traces)
        throw UsageError("batch: --max-bytes needs --traces (it bounds the traces)");
      batch.progress_tty = ::isatty(2) != 0;
      static StopFlags stop;  // static: the kept handlers may still set it on the way out
      StopSignalScope signals(stop);
      batch.stop = &stop;
      const int status = batch_command(batch);
      if (status == 130) signals.keep();  // exiting: a further Ctrl-C must not cut the last writes
      return status;
    }
  } catch (const InputError& e) {
    std::cerr << "hunt: error: " << e.what() << "\n";
    return 2;
  } catch (const UsageError& e) {
    std::cerr << "hunt: error: " << e.what() << "\n";
    return 2;
  } catch (const OutputBudgetError& e) {
    std::cerr << "hunt: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "hunt: internal error: " << e.what() << "\n";
    return 1;
  }
  return 2;
}

}  // namespace hunt
