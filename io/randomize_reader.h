// Reading a `randomize:` block, shared by world files and sweep files. Internal to io/
// (needs yaml-cpp).
#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "hunt/randomize.h"

namespace hunt {

// Checks every entry on its own (key path syntax, distribution name, arity, finite numbers,
// lo <= hi, sigma and half-widths >= 0) and against the others (no key twice, no key inside
// another); throws InputError at SOURCE:LINE:COL of the offending node. `line`/`col` locate
// the block for nodes without a mark.
std::vector<RandomizeEntry> read_randomize_block(const YAML::Node& block, const std::string& source,
                                                 int line, int col);

// The block's entries as YAML flow text per key (for writing them back).
std::string randomize_flow_text(const YAML::Node& n);

}  // namespace hunt
