#include "figures/figure.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>

#include "experiments/batch.h"
#include "io/sweep_spec.h"
#include "hunt/world_loader.h"
#include "strategies/catalog.h"

namespace hunt::figures {

namespace {

std::mutex context_mu;
std::optional<Context> made_with;  // the context of the latest Figure::make call

void remember(const Context& ctx) {
  std::lock_guard<std::mutex> lock(context_mu);
  made_with = ctx;
}

// The worlds directory as `hunt figures` looks for it without --worlds.
std::filesystem::path default_worlds() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("HUNT_WORLDS"); env && *env) return env;
  if (fs::is_directory("worlds")) return "worlds";
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  for (int up = 0; !ec && up < 5 && !exe.empty(); ++up) {
    exe = exe.parent_path();
    if (fs::is_directory(exe / "worlds")) return exe / "worlds";
  }
  return "worlds";
}

}  // namespace

Context caption_context() {
  {
    std::lock_guard<std::mutex> lock(context_mu);
    if (made_with) return *made_with;
  }
  Context c;
  c.worlds = default_worlds();
  c.sweeps = c.worlds.parent_path() / "sweeps";
  c.quiet = true;
  return c;
}

std::string Caption::text(const Context& ctx) const {
  if (!body_) return head_;
  try {
    return head_ + body_(ctx);
  } catch (const std::exception& e) {
    return head_ +
           "(this caption is written from the shipped run, which could not be made: " + e.what() +
           ")";
  }
}

std::ostream& operator<<(std::ostream& os, const Caption& c) {
  return os << static_cast<std::string>(c);
}

void Registry::add(Figure f) {
  f.make = [make = std::move(f.make)](const Context& ctx) {
    remember(ctx);
    return make(ctx);
  };
  figures_.push_back(std::move(f));
}

const Registry& registry() {
  static const Registry r = [] {
    Registry reg;
    add_bcsla_figures(reg);
    add_lilcs_figures(reg);
    add_ddr_figures(reg);
    return reg;
  }();
  return r;
}

WorldSpec load_shipped_world(const Context& ctx, const std::string& file) {
  return load_world_file((ctx.worlds / file).string(), {}, strategy_catalog());
}

std::string missing_results_note(const Context& ctx, const std::string& stem) {
  namespace fs = std::filesystem;
  const std::string file = (ctx.sweeps / (stem + ".yaml")).string();
  const SweepSpec sweep = load_sweep_file(file);
  const fs::path dir = sweep_results_dir(ctx.results, sweep);
  const size_t want = sweep.episode_count();
  std::error_code ec;
  if (!fs::exists(dir / "results.csv", ec)) {
    std::string note = "no results of sweep " + sweep.name + " in " + dir.string() +
                       "/ (the folder named by its `name:`): "
                       "running its " +
                       std::to_string(want) + " episodes there, as `hunt batch " + file +
                       " --out " + dir.string() + "` would";
    if (const fs::path by_stem = ctx.results / stem;
        by_stem != dir && fs::exists(by_stem / "results.csv", ec))
      note += " (" + by_stem.string() +
              "/ holds a results.csv, but is not the folder of the sweep's name: rename it to " +
              dir.string() + " to use it)";
    return note;
  }
  std::ifstream in(dir / "results.csv", std::ios::binary);
  size_t lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  const size_t have = lines > 0 ? lines - 1 : 0;  // below the header
  if (have >= want) return "";
  return (dir / "results.csv").string() + " has " + std::to_string(have) + " of the sweep's " +
         std::to_string(want) + " episodes: running the other " + std::to_string(want - have) +
         " there, as `hunt batch " + file + " --resume --out " + dir.string() + "` would";
}

std::filesystem::path sweep_aggregate(const Context& ctx, const std::string& stem) {
  BatchOptions o;
  o.sweep = (ctx.sweeps / (stem + ".yaml")).string();
  const std::filesystem::path dir = sweep_results_dir(ctx.results, o.sweep);
  o.out = dir.string();
  o.jobs = ctx.jobs;
  o.resume = true;
  o.quiet = ctx.quiet;
  o.progress_tty = ::isatty(2) != 0;
  o.resume_hint = "`hunt figures` goes on from there when run again";
  o.stop = ctx.stop;
  // Said even with -q: a figure must not spend minutes on episodes without a word of why.
  if (const std::string note = missing_results_note(ctx, stem); !note.empty())
    std::cerr << "hunt figures: " << note << "\n";
  if (batch_command(o) == 130)
    throw Interrupted("interrupted while running the episodes of " + o.sweep);
  return dir / "aggregate.csv";
}

}  // namespace hunt::figures
