// One thing wrong with a world's content, as check_world (include/hunt/check_world.h) and a
// strategy's own check (StrategyInfo::check) report it: the key path of the value at fault, in
// the spelling of world files and `--set`, and what is wrong with it.
#pragma once

#include <string>
#include <vector>

namespace hunt {

struct Problem {
  std::string key;   // "team.params.tau_deg", "robots[1].pose"; "" for the world as a whole
  std::string text;  // "must be in [0, 180], got 720"
  // How `text` ends by quoting the value at `key` ("720"), or "" when it quotes none: a world
  // file's reader quotes the value as the file spells it instead (1e3 where the value is 1000).
  std::string value;
  // Other values the problem is as much about, in the order to name them when the world file
  // does not write `key` (the reader names the first of key, also... the file writes).
  std::vector<std::string> also;

  // "KEY.PATH: text" (text alone for ""): what Episode's refusal says.
  std::string message() const { return key.empty() ? text : key + ": " + text; }
  bool operator==(const Problem&) const = default;
};

}  // namespace hunt
