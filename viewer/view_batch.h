// The batch side of `hunt view` (viewer/view_batch.cpp): the episodes `hunt batch --traces`
// kept, and a CSV reader that takes fields by header name.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace hunt {

// Rows of a CSV file (quoted fields unquoted); a torn last line without its line end is left
// out. Empty when the file cannot be read.
std::vector<std::vector<std::string>> read_csv_file(const std::filesystem::path& p);

// An episode directory DIR/traces/p<point>_s<seed>/ with its trace.csv, and what results.csv
// says of it: its grid point's swept keys as `--set` overrides (`random:` columns left out),
// its outcome and steps.
struct BatchEpisode {
  std::filesystem::path dir;
  int point = 0;
  uint64_t seed = 0;
  std::vector<std::string> sets;
  std::string outcome, steps;
};
std::vector<BatchEpisode> batch_episodes(const std::filesystem::path& batch_dir);

}  // namespace hunt
