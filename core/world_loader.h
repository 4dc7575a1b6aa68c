// Loads a world file (YAML, interface.md §1) into an immutable WorldSpec, applying
// `--set KEY=VALUE` overrides, filling the papers' defaults and rejecting every bad or
// physically impossible input with file:line:column and the key path.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "core/strategy_catalog.h"
#include "core/world_spec.h"

namespace hunt {

// A bad input. what() is the full message: "FILE:LINE:COL: KEY.PATH: problem".
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, int column, std::string key, std::string problem);
  const std::string& file() const { return file_; }
  int line() const { return line_; }      // 1-based; 0 when unknown
  int column() const { return column_; }  // 1-based; 0 when unknown
  const std::string& key() const { return key_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_, key_, problem_;
  int line_, column_;
};

// overrides: "KEY=VALUE" strings as given to --set (VALUE is parsed as YAML).
WorldSpec load_world_file(const std::string& path, const std::vector<std::string>& overrides,
                          const StrategyCatalog& catalog);
// The same from text in memory; `source` names it in error messages.
WorldSpec load_world_text(const std::string& text, const std::string& source,
                          const std::vector<std::string>& overrides,
                          const StrategyCatalog& catalog);

// The closest candidate by edit distance, or "" when none is close enough to suggest.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace hunt
