// Which experiment a batch directory holds: a fingerprint of the resolved sweep (every grid
// point's world after set/grid/zip, the seeds, the randomize entries, record:, the results
// columns, the name, version and file hash of each plugin whose strategy it runs) and of hunt's
// version, kept in DIR/sweep.json beside results.csv. `--resume`,
// `hunt figures` and `--merge` go on with, or combine, only results of the same
// fingerprint, so an edited sweep or world file never mixes with old rows.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "hunt/sweep_spec.h"
#include "hunt/world_loader.h"

namespace hunt {

struct SweepIdentity {
  std::string version;  // hunt's (CMakeLists.txt `project(hunt VERSION …)`)
  std::string name;     // the sweep's `name:` (for titles and messages only; not hashed)
  std::string sweep;    // the sweep file as given (for messages only; not hashed)
  std::string world;    // its base world file (for messages only)
  // The plugins of the grid points' strategies, described (PluginInfo::describe(): name, version,
  // path, file hash); their names, versions and hashes are the hashed part `plugins`.
  std::vector<std::string> plugins;
  // The hashed parts, name → 16 hex digits, in the order a difference is named.
  std::vector<std::pair<std::string, std::string>> parts;
  std::string fingerprint;  // 16 hex digits over the version and every part
  size_t episodes = 0;      // of the whole sweep
  int shard_index = 0, shard_count = 1;

  // Episodes of the shard: those k < episodes with k mod shard_count == shard_index.
  size_t shard_episodes() const;
  std::string shard() const {
    return std::to_string(shard_index) + "/" + std::to_string(shard_count);
  }
};

// The identity of `s` run as shard I/N; `points` are its grid points' worlds (load order),
// `header` the results.csv header it writes.
SweepIdentity sweep_identity(const SweepSpec& s, const std::vector<WorldTemplate>& points,
                             const std::string& header, int shard_index, int shard_count);

// DIR/sweep.json text (same identity ⇒ same bytes).
std::string sweep_json(const SweepIdentity& id);

// Reads a sweep.json; throws UsageError naming the file when it is missing or malformed.
SweepIdentity read_sweep_json(const std::filesystem::path& file);

// "" when both have one fingerprint; else what differs first, in words ("the seeds
// differ", "hunt's version differs (0.1.0 vs 0.2.0)", …).
std::string identity_difference(const SweepIdentity& old_id, const SweepIdentity& new_id);

// "" when `old_id` may be `now`'s sweep; otherwise, when it names another one (another
// `name:`, so another experiment rather than an edit of this one), the message saying so:
// "DIR holds the results of a different sweep, 'NAME' (FILE, fingerprint F), not of 'NOW'
// (FILE, fingerprint G)". Fingerprints equal: "". A sweep.json without a name (an older
// hunt's) names no other sweep.
std::string other_sweep(const std::filesystem::path& dir, const SweepIdentity& old_id,
                        const SweepIdentity& now);

// `--resume` before it reads DIR/results.csv: throws UsageError when DIR/sweep.json is
// readable and names another sweep (other_sweep), so that sweep is what the message names
// rather than the columns or a world file it differs in. Nothing when there is no readable
// sweep.json (require_same_sweep says so).
void refuse_other_sweep(const std::filesystem::path& dir, const SweepIdentity& now);

// `--resume` (and `hunt figures`) on DIR: throws UsageError (exit status 2) unless
// DIR/sweep.json holds `now`'s fingerprint and shard, naming the difference and what to do.
void require_same_sweep(const std::filesystem::path& dir, const SweepIdentity& now);

}  // namespace hunt
