// What the hostile-file tests share: a small finished batch to tamper with, and commands run
// under a guard (a hang shows as exit 124 instead of a stuck suite; not a timing assertion).
#pragma once

#include <filesystem>
#include <string>

#include "test_helpers.h"

namespace hunt_test {

namespace fs = std::filesystem;

inline Proc guarded(const std::string& args) {
  return run_command("timeout 120 " + std::string(HUNT_EXE) + " " + args + " 2>&1");
}

// Two grid points (max_steps 20 and 30) × seeds 1, 2: four short episodes.
inline std::string small_sweep() {
  return "name: small\nworld: " + world("greedy_arena.yaml") +
         "\ngrid: {max_steps: [20, 30]}\nseeds: [1, 2]\n";
}

// Runs the small sweep into DIR/o (--reproducible); returns the sweep file's path.
inline fs::path finished_batch(const fs::path& dir, const std::string& extra = "") {
  spit(dir / "s.yaml", small_sweep());
  const Proc p = run_hunt("batch " + (dir / "s.yaml").string() + " --quiet --reproducible -j 1 " +
                          extra + " --out " + (dir / "o").string());
  if (p.status != 0) throw std::runtime_error("the small batch failed: " + p.out);
  return dir / "s.yaml";
}

// The index of a column of a results.csv header (plain names only).
inline size_t column_of(const std::string& header, const std::string& name) {
  size_t col = 0, start = 0;
  for (;;) {
    const size_t comma = header.find(',', start);
    if (header.substr(start, comma - start) == name) return col;
    if (comma == std::string::npos) throw std::runtime_error("no column " + name);
    start = comma + 1;
    ++col;
  }
}

// Replaces field `col` of line `line` (0 = header) of a CSV text of plain fields; returns the
// 1-based character column where the new value starts.
inline size_t replace_field(std::string& text, size_t line, size_t col, const std::string& value) {
  size_t at = 0;
  for (size_t l = 0; l < line; ++l) at = text.find('\n', at) + 1;
  size_t start = at;
  for (size_t c = 0; c < col; ++c) start = text.find(',', start) + 1;
  const size_t end = text.find_first_of(",\n", start);
  text.replace(start, end - start, value);
  return start - at + 1;
}

}  // namespace hunt_test
