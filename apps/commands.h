// The subcommands as plain functions, so tests call the same code the command line does.
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "hunt/episode_result.h"
#include "hunt/world_spec.h"
#include "hunt/errors.h"
#include "render/frame_options.h"

namespace hunt {

struct RunOptions {
  std::string world;
  std::optional<uint64_t> seed;
  std::optional<std::string> strategy;  // --strategy (given empty: refused, not ignored)
  std::vector<std::string> sets;
  std::string out;
  bool quiet = false;
  bool json = false;  // --json: summary.json on stdout instead of the one line
  bool reproducible = false;
  bool trace_sensors = false;  // --trace-sensors: s0..s8 on every trace.csv row
  bool no_trace = false;       // --no-trace: no trace.csv (summary.json and world.yaml only)
  FrameCliOptions frames;
  std::optional<uint64_t> max_bytes;  // --max-bytes: the outputs' budget when below the free space
};

// `hunt probe WORLD`: the nine sector readings of every agent at one step, as CSV on stdout.
struct ProbeOptions {
  std::string world;
  std::optional<uint64_t> seed;
  std::optional<std::string> strategy;  // --strategy (given empty: refused, not ignored)
  std::vector<std::string> sets;
  int step = 0;  // --step K: after K ticks (0: the initial state)
};

struct RenderOptions {
  std::string dir;  // a `hunt run` output directory (trace.csv, world.yaml)
  std::string out;  // frames directory (default DIR/frames)
  FrameCliOptions frames;
  bool quiet = false;
  std::optional<uint64_t> max_bytes;  // --max-bytes
};

struct FiguresOptions {
  std::string out = "out/figures";
  std::string only;  // ID[,ID]...
  bool list = false;
  std::string worlds;   // directory of the shipped worlds (default: found, see figures)
  std::string sweeps;   // directory of the shipped sweeps (default: beside worlds/)
  std::string results;  // sweep results (default: OUT/batch)
  int jobs = 0;         // threads for sweeps still to run (0: all cores)
  bool quiet = false;
};

struct CheckOptions {
  std::string world;
  std::optional<uint64_t>
      seed;  // --seed: the world of that seed, drawn as `hunt run --seed` draws it
  std::optional<std::string> strategy;  // --strategy: team.strategy, as `hunt run --strategy`
  std::vector<std::string> sets;
  bool resolved = false;
};

// `hunt stats DIR`: aggregate.csv rewritten from DIR/results.csv, paired.csv, Markdown tables.
struct StatsOptions {
  std::string dir;
  std::string paired;      // --paired KEY=A,B
  std::string table;       // --table md: the tables on stdout
  bool facts = false;      // --facts: the Markdown table also gives each recorded fact's mean
  bool facts_max = false;  // --facts-max: ... and its maximum
  std::vector<std::string>
      by;          // --by K1,K2: Markdown rows pool the points that agree on these keys
  int digits = 4;  // --digits: significant digits of the facts in the Markdown tables
  // --below FACT=X (repeatable, comma-separated): the Markdown tables also count, per row,
  // the runs whose FACT is below X, "k of m" over the m runs that have the fact.
  std::vector<std::string> below;
  bool quiet = false;
};

// `hunt view DIR`: DIR/view.html, a self-contained page of a run or of a batch.
struct ViewOptions {
  std::string dir;
  std::string out;               // the page (default DIR/view.html)
  std::string size = "800x800";  // --size WxH of the scene
  std::string overlay;           // --overlay LIST (default: every overlay a trace can redraw)
  int every = 0;                 // --every K: keep every K-th step (0: all, or fewer for long runs)
  bool no_episodes = false;      // batch: only the batch page, not the episodes' pages
  bool quiet = false;
};

// Loads a world with the strategy catalog, --set overrides, --strategy and --seed.
WorldSpec load_world_for_run(const std::string& path, const std::vector<std::string>& sets,
                             const std::string& strategy, std::optional<uint64_t> seed);
// The --strategy NAME given, or "" when none was: a UsageError unless NAME is a plain word
// (engine/text_rules.h), so that neither '' (once ignored) nor a YAML text passes as one.
std::string strategy_option(const std::optional<std::string>& strategy);

int run_command(const RunOptions& o);
// What `hunt run` prints on success: "OUTCOME after STEPS steps; DIR: FILES" (the files it
// wrote there: summary.json, world.yaml, trace.csv unless --no-trace, the frames and video).
std::string run_line(const EpisodeResult& r, const std::filesystem::path& out, bool trace,
                     std::optional<int> frames, bool video);
int check_command(const CheckOptions& o);
// Prints the probe CSV to `out` (notes, such as an episode ending before --step, to `err`).
int probe_command(const ProbeOptions& o, std::ostream& out, std::ostream& err);
int render_command(const RenderOptions& o);
int figures_command(const FiguresOptions& o);
// Tables to `out`; collapse warnings and the closing note to `err`.
int stats_command(const StatsOptions& o, std::ostream& out, std::ostream& err);
// The page's path and size to `out`; warnings and notes to `err`.
int view_command(const ViewOptions& o, std::ostream& out, std::ostream& err);
// What `hunt check` prints.
std::string describe_world(const WorldSpec& spec);
// An angle in radians as degrees for people: the conversion's last-bit noise rounded off (12
// significant digits), then the shortest text of that (0.5235987755982988 rad gives "30").
std::string degrees_text(double rad);

}  // namespace hunt
