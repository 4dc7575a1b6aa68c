// The subcommands as plain functions, so tests call the same code the command line does.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/world_spec.h"

namespace hunt {

// A bad option or an unusable output location (exit status 2).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunOptions {
  std::string world;
  std::optional<uint64_t> seed;
  std::string strategy;
  std::vector<std::string> sets;
  std::string out;
  bool quiet = false;
  bool reproducible = false;
};

struct CheckOptions {
  std::string world;
  std::vector<std::string> sets;
  bool resolved = false;
};

// Loads a world with the strategy catalog, --set overrides, --strategy and --seed.
WorldSpec load_world_for_run(const std::string& path, const std::vector<std::string>& sets,
                             const std::string& strategy, std::optional<uint64_t> seed);

int run_command(const RunOptions& o);
int check_command(const CheckOptions& o);
// What `hunt check` prints.
std::string describe_world(const WorldSpec& spec);

}  // namespace hunt
