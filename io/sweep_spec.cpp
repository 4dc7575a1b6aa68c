#include "hunt/sweep_spec.h"
#include "engine/did_you_mean.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <cctype>
#include <limits>

#include <yaml-cpp/yaml.h>

#include "engine/text_rules.h"
#include "hunt/limits.h"
#include "hunt/plugin_loader.h"
#include "io/located_value.h"
#include "io/randomize_reader.h"
#include "hunt/world_loader.h"
#include "io/yaml_document.h"

namespace hunt {

namespace {

struct Where {
  int line = 1, col = 1;
};

Where where(const YAML::Node& n, Where fallback = {}) {
  const YAML::Mark m = n.Mark();
  if (m.is_null() || m.line < 0) return fallback;
  return {m.line + 1, m.column + 1};
}

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}
  [[noreturn]] void fail(Where w, const std::string& key, const std::string& problem) const {
    throw InputError(source_, w.line, w.col, key, problem);
  }
  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

std::string flow_text(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

bool is_key_path(const std::string& k) {
  if (k.empty()) return false;
  for (char c : k)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
          c == '[' || c == ']'))
      return false;
  return true;
}

std::vector<SweepAxis> read_axes(const Reader& r, const YAML::Node& map, const std::string& section,
                                 Where at) {
  if (!map.IsMap()) r.fail(where(map, at), section, "expected a map of key path -> list of values");
  std::vector<SweepAxis> axes;
  for (const auto& kv : map) {
    const Where kw = where(kv.first, at);
    if (!kv.first.IsScalar()) r.fail(kw, section, "keys must be world key paths");
    const std::string key = kv.first.Scalar();
    const std::string path = section + "." + key;
    for (const auto& a : axes)
      if (a.key == key) r.fail(kw, path, "duplicate key");
    if (!is_key_path(key))
      r.fail(kw, path, "not a key path (like team.strategy, evader.pose or robots[0].pose)");
    if (!kv.second.IsSequence() || kv.second.size() == 0)
      r.fail(where(kv.second, kw), path, "expected a non-empty list of values");
    SweepAxis axis;
    axis.key = key;
    axis.line = kw.line;
    axis.col = kw.col;
    for (const auto& v : kv.second) {
      const Where vw = where(v, kw);
      if (!v.IsDefined() || v.IsNull()) r.fail(vw, path, "a value is empty");
      axis.values.push_back({flow_text(v), vw.line, vw.col});
    }
    axes.push_back(std::move(axis));
  }
  return axes;
}

// The sweep's YAML. The YAML reader takes every '?' in a [flow, list] for a key indicator, so
// `record: [bcsla.first_seen_at?]` is not YAML to it: said so at that '?', with the two
// spellings it reads.
YAML::Node parse_sweep_yaml(const std::string& text, const std::string& source) {
  try {
    return parse_yaml_text(text, source, "sweep file");
  } catch (const InputError& e) {
    size_t at = 0;  // the start of the error's line
    for (int line = 1; line < e.line(); ++line) {
      at = text.find('\n', at);
      if (at == std::string::npos) throw;
      ++at;
    }
    const size_t c = at + static_cast<size_t>(e.column()) - 1;
    if (e.column() < 1 || c >= text.size() || text[c] != '?') throw;
    throw InputError(
        e.file(), e.line(), e.column(), e.key(),
        e.problem() +
            ": a '?' in a [flow, list] needs quotes, as in record: [\"bcsla.first_seen_at?\"], "
            "or list the facts one a line (- bcsla.first_seen_at?)");
  }
}

// `set: [seed=5]` (spaces around the key allowed, as --set takes them).
bool is_seed_set(const std::string& kv) {
  std::string key = kv.substr(0, kv.find('='));
  key.erase(0, key.find_first_not_of(" \t"));
  key.erase(key.find_last_not_of(" \t") + 1);
  return key == "seed";
}

uint64_t read_u64(const Reader& r, const YAML::Node& n, const std::string& key, Where at) {
  const Where w = where(n, at);
  if (!n.IsScalar()) r.fail(w, key, "expected a non-negative integer");
  // A quoted "5" or a tagged !!str 5 is a string, as in a world file (io/located_value.h).
  if (!plain_untagged(n))
    r.fail(w, key, "expected a non-negative integer written plain, got " + describe(n));
  const std::string s = n.Scalar();
  if (s.empty() || s.size() > 19)
    r.fail(w, key, "expected a non-negative integer, got '" + s + "'");
  uint64_t v = 0;
  for (char c : s) {
    if (c < '0' || c > '9') r.fail(w, key, "expected a non-negative integer, got '" + s + "'");
    v = v * 10 + static_cast<uint64_t>(c - '0');
  }
  return v;
}

std::vector<uint64_t> read_seeds(const Reader& r, const YAML::Node& n, Where at) {
  const Where w = where(n, at);
  std::vector<uint64_t> seeds;
  if (n.IsSequence()) {
    if (n.size() == 0) r.fail(w, "seeds", "expected at least one seed");
    if (n.size() > limits::kMaxSeeds)
      r.fail(w, "seeds",
             std::to_string(n.size()) + " seeds, more than " + std::to_string(limits::kMaxSeeds) +
                 " (engine limit kMaxSeeds)");
    for (size_t i = 0; i < n.size(); ++i)
      seeds.push_back(read_u64(r, n[i], "seeds[" + std::to_string(i) + "]", w));
  } else if (n.IsMap()) {
    uint64_t from = 1, count = 0;
    bool have_count = false;
    for (const auto& kv : n) {
      const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "";
      const Where kw = where(kv.first, w);
      if (k == "from") {
        from = read_u64(r, kv.second, "seeds.from", kw);
      } else if (k == "count") {
        count = read_u64(r, kv.second, "seeds.count", kw);
        have_count = true;
      } else {
        const std::string s = did_you_mean(k, {"from", "count"});
        r.fail(kw, "seeds." + k,
               "unknown key" + (s.empty() ? std::string("; expected from, count")
                                          : "; did you mean '" + s + "'?"));
      }
    }
    if (!have_count) r.fail(w, "seeds.count", "missing required key 'count'");
    if (count == 0 || count > limits::kMaxSeeds)
      r.fail(w, "seeds.count",
             "must be between 1 and " + std::to_string(limits::kMaxSeeds) +
                 " (engine limit kMaxSeeds), got " + std::to_string(count));
    if (from > std::numeric_limits<uint64_t>::max() - count)
      r.fail(w, "seeds", "seed range overflows");
    for (uint64_t i = 0; i < count; ++i) seeds.push_back(from + i);
  } else {
    r.fail(w, "seeds", "expected {from: N, count: M} or a list of seeds");
  }
  // Sorted copy: linear-logarithmic, where comparing every pair took hours for 1e7 seeds.
  std::vector<uint64_t> sorted = seeds;
  std::sort(sorted.begin(), sorted.end());
  const auto dup = std::adjacent_find(sorted.begin(), sorted.end());
  if (dup != sorted.end()) r.fail(w, "seeds", "seed " + std::to_string(*dup) + " is listed twice");
  return seeds;
}

// A whole number as decimal digits: exact up to 2^64 and beyond for the products of axis
// lengths that long double (64-bit mantissa) holds exactly, like 256^8 = 2^64.
std::string decimal(long double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.0Lf", x);
  return buf;
}

// The number of grid points and of episodes, counted from the axes' lengths before any
// point is built; the product stops at the first factor past the limit, so it cannot
// overflow (each factor and the limit are far below 2^64 / 2^32).
void check_size(const Reader& r, const SweepSpec& s, Where seeds_at) {
  static_assert(limits::kMaxGridPoints < (uint64_t{1} << 32) &&
                limits::kMaxInputBytes < (uint64_t{1} << 32));
  static_assert(limits::kMaxSeeds < (uint64_t{1} << 32));
  uint64_t points = 1;
  std::vector<const SweepAxis*> axes;
  if (!s.zip.empty()) axes.push_back(&s.zip.front());  // zip lists share one length
  for (const auto& a : s.grid) axes.push_back(&a);
  for (const SweepAxis* a : axes) {
    // points <= kMaxGridPoints < 2^32 and an axis read from a file of kMaxInputBytes has
    // fewer values than that: no overflow.
    points *= a->values.size();
    if (points > limits::kMaxGridPoints) {
      long double all = 1;
      for (const SweepAxis* b : axes) all *= static_cast<long double>(b->values.size());
      const std::string key = (!s.zip.empty() && a == &s.zip.front() ? "zip." : "grid.") + a->key;
      r.fail({a->line, a->col}, key,
             "the grid has " + decimal(all) + " points, more than " +
                 std::to_string(limits::kMaxGridPoints) + " (engine limit kMaxGridPoints)");
    }
  }
  // points <= 1e6 and seeds <= 1e6: the product fits 64 bits.
  const uint64_t episodes = points * s.seeds.size();
  if (episodes > limits::kMaxEpisodes)
    r.fail(seeds_at, "seeds",
           std::to_string(points) + " grid points x " + std::to_string(s.seeds.size()) +
               " seeds = " + std::to_string(episodes) + " episodes, more than " +
               std::to_string(limits::kMaxEpisodes) + " (engine limit kMaxEpisodes)");
}

}  // namespace

std::vector<std::string> SweepSpec::keys() const {
  std::vector<std::string> k;
  for (const auto& a : zip) k.push_back(a.key);
  for (const auto& a : grid) k.push_back(a.key);
  return k;
}

size_t SweepSpec::point_count() const {
  size_t n = zip.empty() ? 1 : zip.front().values.size();
  for (const auto& a : grid) n *= a.values.size();
  return n;
}

std::vector<const SweepValue*> SweepSpec::point(size_t i) const {
  std::vector<const SweepValue*> out(zip.size() + grid.size());
  // Last grid key fastest, the zip index slowest.
  for (size_t g = grid.size(); g-- > 0;) {
    const size_t n = grid[g].values.size();
    out[zip.size() + g] = &grid[g].values[i % n];
    i /= n;
  }
  for (size_t z = 0; z < zip.size(); ++z) out[z] = &zip[z].values[i];
  return out;
}

SweepSpec load_sweep_text(const std::string& text, const std::string& source,
                          const std::string& base_dir) {
  const Reader r(source);
  const YAML::Node doc = parse_sweep_yaml(text, source);
  if (!doc.IsMap())
    r.fail(where(doc), "", "the top level must be a map (name, world, grid, seeds, ...)");
  SweepSpec s;
  s.source = source;
  const std::vector<std::string> allowed{"name", "description", "plugins", "world",  "set",
                                         "grid", "zip",         "seeds",   "record", "randomize"};
  bool have_seeds = false;
  Where world_at{1, 1}, seeds_at{1, 1};
  std::string world_rel;
  std::vector<std::string> seen;
  std::vector<Where> set_at;  // where each `set` entry is written
  for (const auto& kv : doc) {
    const Where kw = where(kv.first);
    const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "";
    for (const auto& o : seen)
      if (o == k) r.fail(kw, k, "duplicate key");
    seen.push_back(k);
    const Where vw = where(kv.second, kw);
    if (k == "name") {
      if (!kv.second.IsScalar() || kv.second.Scalar().empty()) r.fail(vw, k, "expected a name");
      s.name = kv.second.Scalar();
      if (const std::string problem = name_problem(s.name); !problem.empty())
        r.fail(vw, k, problem);
    } else if (k == "description") {
      if (!kv.second.IsScalar()) r.fail(vw, k, "expected text");
      if (const std::string problem = text_problem(kv.second.Scalar(), true); !problem.empty())
        r.fail(vw, k, "the description " + problem);
    } else if (k == "plugins") {
      // Loaded now, before the grid points' worlds are read (relative: from the sweep's folder).
      if (!kv.second.IsSequence()) r.fail(vw, k, "expected a list of plugin paths");
      if (kv.second.size() > limits::kMaxPlugins)
        r.fail(vw, k,
               std::to_string(kv.second.size()) + " plugins, more than " +
                   std::to_string(limits::kMaxPlugins) + " (engine limit kMaxPlugins)");
      for (size_t i = 0; i < kv.second.size(); ++i) {
        const YAML::Node& e = kv.second[i];
        const Where ew = where(e, vw);
        const std::string at = "plugins[" + std::to_string(i) + "]";
        if (!e.IsScalar() || e.Scalar().empty()) r.fail(ew, at, "expected a plugin's path");
        std::filesystem::path p(e.Scalar());
        if (p.is_relative()) p = std::filesystem::path(base_dir) / p;
        try {
          s.plugins.push_back(load_plugin(p.string()).path);
        } catch (const PluginError& err) {
          r.fail(ew, at, err.reason());
        }
      }
    } else if (k == "world") {
      if (!kv.second.IsScalar() || kv.second.Scalar().empty())
        r.fail(vw, k, "expected a world file path");
      world_rel = kv.second.Scalar();
      world_at = vw;
    } else if (k == "set") {
      if (!kv.second.IsSequence()) r.fail(vw, k, "expected a list of KEY=VALUE strings");
      for (size_t i = 0; i < kv.second.size(); ++i) {
        const YAML::Node& e = kv.second[i];
        if (!e.IsScalar() || e.Scalar().find('=') == std::string::npos)
          r.fail(where(e, vw), "set[" + std::to_string(i) + "]", "expected a KEY=VALUE string");
        s.sets.push_back(e.Scalar());
        set_at.push_back(where(e, vw));
      }
    } else if (k == "grid") {
      s.grid = read_axes(r, kv.second, "grid", vw);
    } else if (k == "zip") {
      s.zip = read_axes(r, kv.second, "zip", vw);
      for (const auto& a : s.zip)
        if (a.values.size() != s.zip.front().values.size())
          r.fail({a.line, a.col}, "zip." + a.key,
                 "zip lists must have the same length (" + std::to_string(a.values.size()) +
                     " here, " + std::to_string(s.zip.front().values.size()) + " for " +
                     s.zip.front().key + ")");
    } else if (k == "seeds") {
      s.seeds = read_seeds(r, kv.second, vw);
      seeds_at = vw;
      have_seeds = true;
    } else if (k == "randomize") {
      s.randomize = read_randomize_block(kv.second, source, kw.line, kw.col);
    } else if (k == "record") {
      if (!kv.second.IsSequence() || kv.second.size() == 0)
        r.fail(vw, k, "expected a non-empty list of summary facts BLOCK.KEY (e.g. [ddr.max_M])");
      for (size_t i = 0; i < kv.second.size(); ++i) {
        const YAML::Node& e = kv.second[i];
        const Where ew = where(e, vw);
        const std::string at = "record[" + std::to_string(i) + "]";
        std::string v = e.IsScalar() ? e.Scalar() : "";
        const bool optional = !v.empty() && v.back() == '?';
        if (optional) v.pop_back();
        const size_t dot = v.find('.');
        if (dot == std::string::npos || dot == 0 || dot + 1 == v.size() ||
            v.find('.', dot + 1) != std::string::npos ||
            v.find_first_of(",\"\n ?") != std::string::npos)
          r.fail(ew, at,
                 "expected a summary fact BLOCK.KEY, like ddr.max_M (BLOCK.KEY? when only some "
                 "grid points write BLOCK)");
        for (const auto& o : s.record)
          if (o.text == v) r.fail(ew, at, "'" + v + "' is listed twice");
        RecordedFact fact;
        static_cast<SweepValue&>(fact) = {v, ew.line, ew.col};
        fact.optional = optional;
        s.record.push_back(std::move(fact));
      }
    } else {
      const std::string sug = did_you_mean(k, allowed);
      r.fail(kw, k,
             "unknown key" + (sug.empty() ? "; expected one of name, description, plugins, "
                                            "world, set, grid, zip, seeds, record, randomize"
                                          : "; did you mean '" + sug + "'?"));
    }
  }
  // Every grid point runs every seed of `seeds:`, which set each episode's seed: a swept or
  // set `seed` would be overridden by them (and be a second seed column in results.csv).
  const std::string seeds_hint =
      "an episode's seed comes from `seeds:`" +
      (have_seeds ? " (" + std::to_string(seeds_at.line) + ":" + std::to_string(seeds_at.col) + ")"
                  : std::string()) +
      ", run at every grid point: list the seeds there, e.g. seeds: [1, 5, 9] or {from: 1, count: "
      "20}";
  for (const auto* axes : {&s.zip, &s.grid})
    for (const auto& a : *axes)
      if (a.key == "seed" || a.key == "seeds")
        r.fail({a.line, a.col}, (axes == &s.zip ? "zip." : "grid.") + a.key,
               "not a key to sweep: " + seeds_hint);
  for (size_t i = 0; i < s.sets.size(); ++i)
    if (is_seed_set(s.sets[i]))
      r.fail(set_at[i], "set[" + std::to_string(i) + "]", "seed cannot be set: " + seeds_hint);
  if (s.name.empty()) r.fail({1, 1}, "name", "missing required key 'name'");
  if (world_rel.empty()) r.fail({1, 1}, "world", "missing required key 'world'");
  if (!have_seeds) r.fail({1, 1}, "seeds", "missing required key 'seeds'");
  check_size(r, s, seeds_at);
  for (const auto& z : s.zip)
    for (const auto& g : s.grid)
      if (z.key == g.key) r.fail({g.line, g.col}, "grid." + g.key, "also swept in zip");
  // A drawn value is not a grid coordinate: a draw would hide what is swept (a jitter of a
  // key that holds a swept one adds to it and is fine).
  for (const auto& e : s.randomize)
    for (const auto* axes : {&s.zip, &s.grid})
      for (const auto& a : *axes) {
        const std::string section = axes == &s.zip ? "zip" : "grid";
        const std::string at = " (" + std::to_string(a.line) + ":" + std::to_string(a.col) + ")";
        const KeyRelation rel = key_relation(e.key, a.key);
        if (rel == KeyRelation::Same)
          r.fail({e.line, e.col}, e.where(),
                 "also swept in " + section + at + ": a key is either swept or drawn");
        if (rel == KeyRelation::SecondInside && e.dist != Distribution::Jitter)
          r.fail({e.line, e.col}, e.where(),
                 "would replace the swept key " + section + "." + a.key + at);
      }
  // A relative world path is taken from the sweep file's folder if it exists there, else
  // from the current directory (sweeps/ files name worlds/… from the project root).
  namespace fs = std::filesystem;
  const fs::path rel(world_rel);
  std::error_code ec;
  if (rel.is_relative() && fs::exists(fs::path(base_dir) / rel, ec))
    s.world = (fs::path(base_dir) / rel).lexically_normal().string();
  else if (fs::exists(rel, ec))
    s.world = rel.string();
  else
    r.fail(world_at, "world",
           "world file '" + world_rel +
               "' not found (relative paths are "
               "looked up beside the sweep file, then in the current directory)");
  return s;
}

SweepSpec load_sweep_file(const std::string& path) {
  const std::string base = std::filesystem::path(path).parent_path().string();
  return load_sweep_text(read_text_file(path, "sweep file"), path, base.empty() ? "." : base);
}

}  // namespace hunt
