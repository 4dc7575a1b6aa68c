// Key paths name a value of a world: `team.params.r_s`, `robots[0].pose` (and `robots[*].pose` in
// randomize keys). The loader's messages, `--set`, randomize entries and check_world's problems
// all spell them the same way.
#pragma once

#include <string>
#include <vector>

namespace hunt {

// One step of a key path: a map key, or a list index.
struct PathStep {
  bool is_index = false;
  bool any = false;  // `[*]`: every element of the list (randomize keys only)
  std::string key;
  size_t index = 0;
  int column = 1;  // 1-based column of the step in the text it was parsed from
};

std::string key_path_join(const std::string& parent, const std::string& key);
std::string key_path_index(const std::string& parent, size_t index);
// The path of the map or list holding `path` ("robots[0]" for "robots[0].pose", "robots" for
// "robots[0]", "" for a top-level key).
std::string key_path_parent(const std::string& path);

// Parses a key path alone; `[*]` is accepted only with `wildcard`. Errors are InputErrors naming
// `origin`, line 1 and the column in `key`.
std::vector<PathStep> parse_key_path(const std::string& key, const std::string& origin,
                                     bool wildcard);
// The canonical spelling of steps ("robots[0].pose", "robots[*].pose").
std::string key_path_text(const std::vector<PathStep>& steps);

}  // namespace hunt
