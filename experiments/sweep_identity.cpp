#include "experiments/sweep_identity.h"

#include "output/regular_file.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/fnv1a.h"
#include "hunt/errors.h"
#include "hunt/plugin_loader.h"
#include "hunt/version.h"
#include "io/world_writer.h"
#include "strategies/catalog.h"

namespace hunt {

namespace fs = std::filesystem;

namespace {

void add_axes(Fnv1a& h, const char* what, const std::vector<SweepAxis>& axes) {
  h.field(what);
  for (const auto& a : axes) {
    h.field(a.key);
    for (const auto& v : a.values) h.field(v.text);
  }
}

// How each part's difference is said.
std::string part_difference(const std::string& part, const SweepIdentity& now) {
  if (part == "seeds") return "the seeds differ";
  if (part == "grid") return "the grid or zip (keys or values) differs";
  if (part == "set") return "`set:` differs";
  if (part == "randomize") return "the randomize entries (the sweep's or the world's) differ";
  if (part == "record") return "`record:` differs";
  if (part == "world")
    return "the resolved world of a grid point differs (" +
           (now.world.empty() ? "the world file" : now.world) + ", or a file it names, changed)";
  if (part == "columns") return "the results columns differ";
  return "'" + part + "' differs";
}

}  // namespace

size_t SweepIdentity::shard_episodes() const {
  const auto n = static_cast<size_t>(shard_count), i = static_cast<size_t>(shard_index);
  return episodes > i ? (episodes - i + n - 1) / n : 0;
}

SweepIdentity sweep_identity(const SweepSpec& s, const std::vector<WorldTemplate>& points,
                             const std::string& header, int shard_index, int shard_count) {
  SweepIdentity id;
  id.version = HUNT_VERSION;
  id.name = s.name;
  id.sweep = s.source;
  id.world = s.world;
  id.episodes = s.episode_count();
  id.shard_index = shard_index;
  id.shard_count = shard_count;
  Fnv1a seeds, grid, set, randomize, record, world, columns, plugins;
  for (const uint64_t seed : s.seeds) seeds.field(std::to_string(seed));
  add_axes(grid, "zip", s.zip);
  add_axes(grid, "grid", s.grid);
  for (const auto& v : s.sets) set.field(v);
  for (const auto& r : s.record) record.field(r.text);
  columns.field(header);
  for (const WorldTemplate& p : points) {
    // What an episode of the point runs, minus the seed (the sweep's seeds replace it).
    WorldSpec w = p.base();
    w.seed = 0;
    // The plugins by what they are (name, version, file hash), not where they are: a shard on
    // another machine, or a moved build, is the same experiment.
    w.plugins.clear();
    for (const PluginInfo& pi : plugins_of_world(w)) {
      const std::string d = pi.describe();
      if (std::find(id.plugins.begin(), id.plugins.end(), d) != id.plugins.end()) continue;
      id.plugins.push_back(d);
      plugins.field(pi.name);
      plugins.field(pi.version);
      plugins.field(pi.hash);
    }
    world.field(world_to_yaml(w, &strategy_catalog()));
    randomize.field("point");
    for (const auto& e : p.entries()) {
      randomize.field(e.key);
      randomize.field(e.text);
    }
  }
  id.parts = {{"seeds", seeds.hex()},
              {"grid", grid.hex()},
              {"set", set.hex()},
              {"randomize", randomize.hex()},
              {"record", record.hex()}};
  // Only a sweep that runs a plugin's strategy has the part (the others' fingerprints are as
  // they were before plugins existed).
  if (!id.plugins.empty()) id.parts.emplace_back("plugins", plugins.hex());
  id.parts.emplace_back("world", world.hex());
  id.parts.emplace_back("columns", columns.hex());
  Fnv1a all;
  all.field("hunt " + id.version);
  for (const auto& [name, hash] : id.parts) all.field(name + "=" + hash);
  id.fingerprint = all.hex();
  return id;
}

std::string sweep_json(const SweepIdentity& id) {
  nlohmann::ordered_json j;
  j["fingerprint"] = id.fingerprint;
  j["hunt_version"] = id.version;
  j["name"] = id.name;
  j["sweep"] = id.sweep;
  j["world"] = id.world;
  nlohmann::ordered_json parts;
  for (const auto& [name, hash] : id.parts) parts[name] = hash;
  j["parts"] = parts;
  if (!id.plugins.empty()) j["plugins"] = id.plugins;
  j["episodes"] = id.episodes;
  j["shard"] = id.shard();
  j["shard_episodes"] = id.shard_episodes();
  return j.dump(2) + "\n";
}

SweepIdentity read_sweep_json(const fs::path& file) {
  // A FIFO or device planted as sweep.json is refused without blocking or reading it.
  const std::string text = read_regular_file_or_throw(file, "sweep.json", uint64_t{16} << 20);
  SweepIdentity id;
  try {
    const nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);  // parts in file order
    id.fingerprint = j.at("fingerprint").get<std::string>();
    id.version = j.at("hunt_version").get<std::string>();
    id.name = j.value("name", "");
    id.sweep = j.value("sweep", "");
    id.world = j.value("world", "");
    for (const auto& [name, hash] : j.at("parts").items())
      id.parts.emplace_back(name, hash.get<std::string>());
    if (j.contains("plugins")) id.plugins = j.at("plugins").get<std::vector<std::string>>();
    id.episodes = j.at("episodes").get<size_t>();
    const std::string shard = j.at("shard").get<std::string>();
    const size_t slash = shard.find('/');
    if (slash == std::string::npos) throw std::invalid_argument("shard");
    id.shard_index = std::stoi(shard.substr(0, slash));
    id.shard_count = std::stoi(shard.substr(slash + 1));
    if (id.shard_count < 1 || id.shard_index < 0 || id.shard_index >= id.shard_count)
      throw std::invalid_argument("shard");
  } catch (const std::exception& e) {
    throw UsageError(file.string() + ": not a sweep.json written by hunt batch (" + e.what() + ")");
  }
  return id;
}

std::string identity_difference(const SweepIdentity& old_id, const SweepIdentity& new_id) {
  if (old_id.fingerprint == new_id.fingerprint) return "";
  if (old_id.version != new_id.version)
    return "hunt's version differs (" + old_id.version + " vs " + new_id.version + ")";
  auto list = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : "; ") + x;
    return s.empty() ? std::string("none") : s;
  };
  auto part = [](const SweepIdentity& id, const std::string& name) {
    for (const auto& [n, hash] : id.parts)
      if (n == name) return hash;
    return std::string();
  };
  if (part(old_id, "plugins") != part(new_id, "plugins"))
    return "the plugins of its strategies differ (" + list(old_id.plugins) + " there; " +
           list(new_id.plugins) + " now): a rebuilt or changed plugin gives other results";
  for (const auto& [name, hash] : new_id.parts)
    for (const auto& [old_name, old_hash] : old_id.parts)
      if (old_name == name && old_hash != hash) return part_difference(name, new_id);
  return "the sweep differs";
}

namespace {

std::string delete_hint(const fs::path& dir) {
  return "; delete " + dir.string() + " or write elsewhere (--out)";
}

std::string named(const SweepIdentity& id) {
  return "'" + id.name + "' (" + (id.sweep.empty() ? "" : id.sweep + ", ") + "fingerprint " +
         id.fingerprint + ")";
}

}  // namespace

std::string other_sweep(const fs::path& dir, const SweepIdentity& old_id,
                        const SweepIdentity& now) {
  if (old_id.fingerprint == now.fingerprint || old_id.name.empty() || old_id.name == now.name)
    return "";
  return dir.string() + " holds the results of a different sweep, " + named(old_id) + ", not of " +
         named(now);
}

void refuse_other_sweep(const fs::path& dir, const SweepIdentity& now) {
  const fs::path file = dir / "sweep.json";
  std::error_code ec;
  if (!fs::exists(file, ec)) return;
  SweepIdentity old_id;
  try {
    old_id = read_sweep_json(file);
  } catch (const UsageError&) {
    return;  // a damaged sweep.json: require_same_sweep names it
  }
  if (const std::string m = other_sweep(dir, old_id, now); !m.empty())
    throw UsageError(m + delete_hint(dir));
}

void require_same_sweep(const fs::path& dir, const SweepIdentity& now) {
  const fs::path file = dir / "sweep.json";
  const std::string what_to_do = delete_hint(dir);
  std::error_code ec;
  if (!fs::exists(file, ec))
    throw UsageError(
        (dir / "results.csv").string() +
        " was written by a different sweep, or by a hunt from before sweep fingerprints: there is "
        "no sweep.json beside it to tell" +
        what_to_do);
  const SweepIdentity old_id = read_sweep_json(file);
  if (const std::string m = other_sweep(dir, old_id, now); !m.empty())
    throw UsageError(m + what_to_do);
  if (old_id.fingerprint != now.fingerprint)
    throw UsageError(dir.string() + " holds the results of a different sweep: " +
                     identity_difference(old_id, now) + " (fingerprint " + old_id.fingerprint +
                     " there, " + now.fingerprint + " for " + now.sweep + ")" + what_to_do);
  if (old_id.shard_index != now.shard_index || old_id.shard_count != now.shard_count)
    throw UsageError(dir.string() + " holds shard " + old_id.shard() +
                     " of this sweep, and this run is shard " + now.shard() + what_to_do);
}

}  // namespace hunt
