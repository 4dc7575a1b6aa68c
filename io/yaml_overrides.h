// `--set KEY=VALUE` overrides of a parsed world tree: KEY is a key path such as
// `team.params.r_s` or `robots[0].pose`, VALUE is YAML. Each override remembers which
// tree paths it wrote or created, so errors found later about those nodes can name the
// override instead of the world file. Internal to the world loader (needs yaml-cpp).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "engine/key_path.h"

namespace hunt {

struct Override {
  std::string text;  // "KEY=VALUE" exactly as given
  std::vector<PathStep> steps;
  std::string path;  // canonical key path ("robots[0].pose")
  YAML::Node value;
  int value_column = 1;  // 1-based column where VALUE starts in `text`
  // Paths of map keys this override added to the tree (intermediate maps and, if new,
  // the final key), each with the column of its step in `text`.
  std::vector<std::pair<std::string, int>> created;

  // The "file" that errors about this override name.
  std::string origin() const { return "--set " + text; }
  int key_column() const { return steps.empty() ? 1 : steps.back().column; }
};

// Parses "KEY=VALUE"; throws InputError naming the override on a malformed key or value.
Override parse_override(const std::string& text);

// Writes ov.value at ov.path in `root` (a map), creating missing intermediate maps
// (a null value counts as missing) and recording them in ov.created. A list index past
// the end, or a step through a scalar or a list by name, throws InputError.
void apply_override(YAML::Node root, Override& ov);
// The same from step `from` on, with `cur` the node at `path` (the first `from` steps).
void apply_override_from(YAML::Node cur, Override& ov, size_t from, std::string path);

}  // namespace hunt
