// A sweep: a base world, a grid over key paths (cartesian product) and/or
// a zip of paired lists, seeds, and free conditions drawn per seed (randomize). Every episode is
// identified by its grid point and seed. Like WorldSpec, loaded once and never mutated.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "hunt/randomize.h"

namespace hunt {

struct SweepValue {
  std::string text;       // the value as YAML flow text, ready for KEY=VALUE
  int line = 0, col = 0;  // where it is written in the sweep file (1-based)
};

// A summary fact recorded as a results.csv column. `optional` (written with a trailing `?`,
// `bcsla.first_seen_at?`): the column is empty at the grid points whose world does not
// write the fact's block; it is still checked where the block is written.
struct RecordedFact : SweepValue {
  bool optional = false;
};

struct SweepAxis {
  std::string key;  // a world key path, e.g. team.strategy or evader.pose
  std::vector<SweepValue> values;
  int line = 0, col = 0;
};

struct SweepSpec {
  std::string name;
  std::string source;  // the sweep file
  std::string world;   // the base world file, resolved to a usable path
  // `plugins:`: loaded when the sweep file is read (absolute paths), before its worlds are.
  std::vector<std::string> plugins;
  std::vector<std::string> sets;  // base overrides applied to every episode (KEY=VALUE)
  std::vector<SweepAxis> zip;     // paired lists, all the same length (outermost axis)
  std::vector<SweepAxis> grid;    // cartesian product, first key slowest
  std::vector<uint64_t> seeds;
  // Summary facts added to results.csv after the fixed columns, as BLOCK.KEY (the team
  // strategy's summary.json block, e.g. ddr.max_M; `text` is without an optional's `?`);
  // checked against every grid point's team strategy before anything runs.
  std::vector<RecordedFact> record;
  // Free conditions drawn per episode from its seed (after the world file's own randomize
  // entries; one with the same key replaces the world's). Never a swept key.
  std::vector<RandomizeEntry> randomize;

  // The key paths that identify a grid point, in column order (zip keys, then grid keys).
  std::vector<std::string> keys() const;
  size_t point_count() const;
  // The values of grid point i (aligned with keys()), with their sweep-file locations.
  std::vector<const SweepValue*> point(size_t i) const;
  size_t episode_count() const { return point_count() * seeds.size(); }
};

// Throws InputError (file:line:column: key: problem) for every malformed sweep.
SweepSpec load_sweep_file(const std::string& path);
SweepSpec load_sweep_text(const std::string& text, const std::string& source,
                          const std::string& base_dir);

}  // namespace hunt
