#include "experiments/batch.h"
#include "output/interrupts.h"
#include "engine/did_you_mean.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "output/byte_budget.h"
#include "output/atomic_file.h"
#include "experiments/batch_stats.h"
#include "engine/capture_block.h"
#include "engine/chain_recorder.h"
#include "hunt/errors.h"
#include "engine/run_episode.h"
#include "engine/narrated_episode.h"
#include "engine/narratives.h"
#include "engine/number_format.h"
#include "output/output_lock.h"
#include "output/output_path.h"
#include "output/regular_file.h"
#include "hunt/results_table.h"
#include "experiments/point_aggregate.h"
#include "engine/summary.h"
#include "experiments/sweep_identity.h"
#include "output/temp_names.h"
#include "recording/trace_budget.h"
#include "recording/fan_writer.h"
#include "recording/shapes_writer.h"
#include "recording/trace_writer.h"
#include "engine/trajectory_fingerprint.h"
#include "hunt/sweep_spec.h"
#include "hunt/world_loader.h"
#include "io/world_writer.h"
#include "strategies/catalog.h"
#include "strategies/factory.h"

namespace hunt {

namespace fs = std::filesystem;

namespace {

const char* kResultColumns =
    "seed,outcome,steps,capture_step,first_seen,collisions,min_clearance,fingerprint,sweep_"
    "fingerprint,wall_seconds";

// `drawn`: the keys of the values randomize draws (random:KEY columns), in column order.
std::string results_header(const SweepSpec& s, const std::vector<std::string>& drawn) {
  std::string h = "point";
  for (const auto& k : s.keys()) h += "," + csv_field(k);
  for (const auto& k : drawn) h += "," + csv_field("random:" + k);
  h += std::string(",") + kResultColumns;
  for (const auto& r : s.record) h += "," + r.text;
  return h;
}

std::string read_all(const fs::path& p) { return read_regular_file_or_throw(p, "results.csv"); }

// The header line of a results.csv text (none when it has no complete line).
std::vector<std::string> first_line(const std::string& text) {
  const size_t nl = text.find('\n');
  if (nl == std::string::npos) return {};
  return {text.substr(0, nl)};
}

// An existing results.csv (its complete lines) may only be resumed by the sweep that wrote it.
void require_header(const std::vector<std::string>& lines, const std::string& header,
                    const fs::path& path) {
  if (lines.empty() || lines[0] != header)
    throw UsageError(path.string() + " was written by a different sweep (its columns differ" +
                     (!lines.empty() && lines[0].find(",fingerprint,") == std::string::npos
                          ? "; it has no fingerprint column: an older hunt wrote it)"
                          : ")"));
}

// The rows a results.csv must hold to be this sweep's (hunt/results_table.h).
ResultsSchema schema_of(const SweepSpec& s, const std::string& fingerprint) {
  ResultsSchema schema;
  schema.sweep_fingerprint = fingerprint;
  schema.points = s.point_count();
  schema.seeds.insert(s.seeds.begin(), s.seeds.end());
  schema.keys = [&s](size_t p) {
    std::vector<std::string> v;
    for (const auto* x : s.point(p)) v.push_back(x->text);
    return v;
  };
  return schema;
}

// The file's rows in canonical order (the reader sorts them), under its header.
std::string canonical_results(const ResultsTable& t) {
  std::string out = t.header + "\n";
  for (const auto& e : t.episodes) out += e.raw + "\n";
  return out;
}

class Progress {
 public:
  Progress(size_t total, bool tty, bool quiet) : total_(total), tty_(tty), quiet_(quiet) {
    t0_ = std::chrono::steady_clock::now();
  }
  void done_one(bool success) {
    done_.fetch_add(1);
    if (success) successes_.fetch_add(1);
  }
  void print(bool final) {
    if (quiet_) return;
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const size_t d = done_.load();
    const double rate = secs > 0 ? d / secs : 0.0;
    const double eta = rate > 0 ? (total_ - d) / rate : 0.0;
    char buf[256];
    if (tty_) {
      const int width = 30;
      const int fill = total_ ? static_cast<int>(width * d / total_) : width;
      std::string bar(fill, '#');
      bar += std::string(width - fill, '.');
      std::snprintf(buf, sizeof buf, "\r[%s] %zu/%zu  %.1f ep/s  ETA %.0fs  successes %zu ",
                    bar.c_str(), d, total_, rate, eta, successes_.load());
      std::cerr << buf << (final ? "\n" : "") << std::flush;
    } else {
      std::snprintf(buf, sizeof buf,
                    "batch: %zu/%zu episodes, %.1f ep/s, ETA %.0fs, successes %zu\n", d, total_,
                    rate, eta, successes_.load());
      std::cerr << buf << std::flush;
    }
  }
  bool tty() const { return tty_; }

 private:
  size_t total_;
  bool tty_, quiet_;
  std::atomic<size_t> done_{0}, successes_{0};
  std::chrono::steady_clock::time_point t0_;
};

// The fact BLOCK.KEY of a summary block; null when absent or the block is another.
const SummaryValue* block_value(const std::optional<SummaryBlock>& block, const std::string& fact) {
  if (!block) return nullptr;
  const size_t dot = fact.find('.');
  if (fact.compare(0, dot, block->name) != 0 || dot != block->name.size()) return nullptr;
  return block->find(fact.substr(dot + 1));
}

// A recorded fact: the team strategy's block, else the capture block's (capture.KEY), else
// the narrative's (narrative.KEY).
const SummaryValue* recorded_value(const std::optional<SummaryBlock>& team,
                                   const std::optional<SummaryBlock>& capture,
                                   const std::optional<SummaryBlock>& narrative,
                                   const std::string& fact) {
  if (const SummaryValue* v = block_value(team, fact)) return v;
  if (const SummaryValue* v = block_value(capture, fact)) return v;
  return block_value(narrative, fact);
}

const std::string kNarrativePrefix = "narrative.";
const std::string kCapturePrefix = "capture.";

// "" when `fact` is one of `names`; else " (it has: …)" or "; did you mean '…'?".
std::string known_or_near(const std::string& fact, const std::vector<std::string>& names) {
  const std::string near = did_you_mean(fact, names);
  if (!near.empty()) return "; did you mean '" + near + "'?";
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  return " (it has: " + known + ")";
}

// The recorded facts checked at grid point p (visit_points).
void check_recorded(const SweepSpec& s, size_t p, const WorldSpec& base, std::vector<bool>& applied,
                    std::set<std::string>& blocks) {
  const std::optional<SummaryBlock> block = make_team_strategy(base)->summary_block();
  std::optional<SummaryBlock> capture, narrative;
  if (world_hunts(base)) capture = capture_block(CaptureFacts{});  // its keys
  if (!base.narrative.empty())
    narrative = narrative_block(RunLog{}, NarrativeResult{});  // its keys
  if (block) blocks.insert(block->name);
  if (capture) blocks.insert(capture->name);
  if (narrative) blocks.insert(narrative->name);
  for (size_t i = 0; i < s.record.size(); ++i) {
    const RecordedFact& rec = s.record[i];
    if (rec.optional) {
      const std::string wanted = rec.text.substr(0, rec.text.find('.'));
      const bool writes = (block && block->name == wanted) ||
                          (capture && capture->name == wanted) ||
                          (narrative && narrative->name == wanted);
      if (!writes) continue;  // an empty column at this point
      applied[i] = true;
    }
    if (recorded_value(block, capture, narrative, rec.text)) continue;
    const std::string where = "record[" + std::to_string(i) + "]";
    const std::string team = "team strategy '" + base.team.name + "'";
    if (rec.text.rfind(kCapturePrefix, 0) == 0) {
      if (!capture)
        throw InputError(s.source, rec.line, rec.col, where,
                         "'" + rec.text + "' is a capture fact, and the " + team + " (grid point " +
                             std::to_string(p) + ") does not hunt: capture does not apply to it");
      std::vector<std::string> names;
      for (const auto& v : capture->values) names.push_back(kCapturePrefix + v.key);
      throw InputError(
          s.source, rec.line, rec.col, where,
          "'" + rec.text + "' is not in the capture block" + known_or_near(rec.text, names));
    }
    if (rec.text.rfind(kNarrativePrefix, 0) == 0) {
      if (!narrative)
        throw InputError(s.source, rec.line, rec.col, where,
                         "'" + rec.text + "' is a narrative fact, and the world (grid point " +
                             std::to_string(p) + ") names no narrative: set `narrative: NAME` in " +
                             s.world);
      std::vector<std::string> names;
      for (const auto& v : narrative->values) names.push_back(kNarrativePrefix + v.key);
      throw InputError(
          s.source, rec.line, rec.col, where,
          "'" + rec.text + "' is not in the narrative block" + known_or_near(rec.text, names));
    }
    if (!block)
      throw InputError(s.source, rec.line, rec.col, where,
                       team + " (grid point " + std::to_string(p) + ") writes no summary block");
    std::vector<std::string> names;
    for (const auto& v : block->values) names.push_back(block->name + "." + v.key);
    const std::string near = did_you_mean(rec.text, names);
    throw InputError(s.source, rec.line, rec.col, where,
                     "'" + rec.text + "' is not in the summary of " + team + " (grid point " +
                         std::to_string(p) + ")" +
                         (near.empty() ? "" : "; did you mean '" + near + "'?"));
  }
}

// Loads the world of every grid point once, handing each to `use` as it is checked (a dry run
// keeps none: memory stays flat in the number of points); an error caused by a sweep value is
// reported at that value in the sweep file.
// Thrown when the caller's signals stop the checking of the points (nothing is written yet).
struct StoppedWhileChecking {};

void visit_points(const SweepSpec& s, const std::function<void(size_t, WorldTemplate&&)>& use,
                  const StopFlags* stop = nullptr) {
  const auto keys = s.keys();
  const WorldSource world = WorldSource::read_file(s.world);  // parsed once for every point
  std::vector<bool> applied(s.record.size(), false);
  std::set<std::string> blocks;  // what the grid points write, for the message
  for (size_t p = 0; p < s.point_count(); ++p) {
    // A signal ends the checking of a million points too, not only the episodes.
    if (stop && stop->interrupted.load()) throw StoppedWhileChecking{};
    std::optional<WorldTemplate> loaded;
    const auto values = s.point(p);
    std::vector<std::string> sets = s.sets;
    for (size_t k = 0; k < keys.size(); ++k) sets.push_back(keys[k] + "=" + values[k]->text);
    try {
      loaded.emplace(WorldTemplate::from_source(world, sets, strategy_catalog(), s.randomize));
      check_world_narrative(loaded->base());  // (a sweep value may name it)
    } catch (const InputError& e) {
      for (size_t k = 0; k < keys.size(); ++k)
        if (e.file() == "--set " + keys[k] + "=" + values[k]->text) {
          const bool in_zip = k < s.zip.size();
          throw InputError(s.source, values[k]->line, values[k]->col,
                           std::string(in_zip ? "zip." : "grid.") + keys[k], e.problem());
        }
      for (const auto& set : s.sets)
        if (e.file() == "--set " + set)
          throw InputError(s.source, 1, 1, "set", set + ": " + e.problem());
      throw;
    }
    // Every recorded fact must be in the summary block of every grid point's team strategy,
    // or (capture.KEY) in the capture block of a grid point whose world hunts, or
    // (narrative.KEY) in the narrative block of a grid point whose world names a narrative.
    // An optional fact (BLOCK.KEY?) is checked only at the grid points that write BLOCK, and
    // must apply to one at least (a misspelt BLOCK would otherwise be an empty column).
    if (!s.record.empty()) check_recorded(s, p, loaded->base(), applied, blocks);
    use(p, std::move(*loaded));
  }
  for (size_t i = 0; i < s.record.size(); ++i) {
    const RecordedFact& rec = s.record[i];
    if (!rec.optional || applied[i]) continue;
    std::string written;
    for (const auto& b : blocks) written += (written.empty() ? "" : ", ") + b;
    throw InputError(
        s.source, rec.line, rec.col, "record[" + std::to_string(i) + "]",
        "'" + rec.text + "?': no grid point writes a '" + rec.text.substr(0, rec.text.find('.')) +
            "' block, so the column would be empty everywhere (" +
            (written.empty() ? std::string("they write none") : "they write: " + written) + ")");
  }
}

std::vector<WorldTemplate> load_points(const SweepSpec& s, const StopFlags* stop = nullptr) {
  std::vector<WorldTemplate> specs;
  visit_points(
      s, [&](size_t, WorldTemplate&& w) { specs.push_back(std::move(w)); }, stop);
  return specs;
}

// Draws the world of grid point p for every seed, so that a draw making an invalid world is
// found before anything runs. Adds the keys of the drawn values to `keys` in column order (as
// they first appear over the grid points; the keys do not depend on the seed).
void check_point_draws(const SweepSpec& s, size_t p, const WorldTemplate& point,
                       std::vector<std::string>& keys, std::set<std::string>& seen) {
  if (!point.randomized()) return;
  for (const uint64_t seed : s.seeds) {
    WorldSpec w;
    try {
      w = point.draw(seed);
    } catch (const InputError& e) {
      throw InputError(e.file(), e.line(), e.column(), e.key(),
                       e.problem() + " (grid point " + std::to_string(p) + ")");
    }
    try {
      check_world_narrative(w);  // a draw could name it, or take away what it names
    } catch (const InputError& e) {
      throw InputError(e.file(), e.line(), e.column(), e.key(),
                       e.problem() + " (grid point " + std::to_string(p) + ", seed " +
                           std::to_string(seed) + ")");
    }
    for (const auto& v : w.drawn)
      if (seen.insert(v.key).second) keys.push_back(v.key);
  }
}

std::vector<std::string> check_draws(const SweepSpec& s, const std::vector<WorldTemplate>& points) {
  std::vector<std::string> keys;
  std::set<std::string> seen;
  for (size_t p = 0; p < points.size(); ++p) check_point_draws(s, p, points[p], keys, seen);
  return keys;
}

// The world an episode runs: its grid point's, drawn for its seed.
WorldSpec episode_world(const WorldTemplate& point, uint64_t seed) {
  WorldSpec spec = point.randomized() ? point.draw(seed) : point.base();
  spec.seed = seed;
  return spec;
}

std::string result_line(const SweepSpec& s, const std::vector<std::string>& drawn, size_t point,
                        uint64_t seed, const WorldSpec& spec, const EpisodeResult& r,
                        const std::string& sweep_fingerprint, bool reproducible) {
  std::string l = std::to_string(point);
  for (const auto* v : s.point(point)) l += "," + csv_field(v->text);
  for (const auto& k : drawn) {
    l += ",";
    for (const auto& v : spec.drawn)
      if (v.key == k) {
        l += v.numeric ? fmt_double(v.value) : csv_field(v.text);
        break;
      }
  }
  l +=
      "," + std::to_string(seed) + "," + to_string(r.outcome) + "," + std::to_string(r.steps) + ",";
  if (r.capture_step) l += std::to_string(*r.capture_step);
  l += ",";
  if (r.first_seen) l += std::to_string(*r.first_seen);  // empty: the evader was never found
  l += "," + std::to_string(r.collisions) + ",";
  if (std::isfinite(r.min_clearance)) l += fmt_double(r.min_clearance);
  l += ",";
  if (r.fingerprint) l += fingerprint_hex(*r.fingerprint);
  l += "," + sweep_fingerprint + ",";
  if (!reproducible) l += fmt_double(r.wall_seconds);
  for (const auto& rec : s.record) {
    l += ",";
    const SummaryValue* v = recorded_value(r.block, r.capture, r.narrative, rec.text);
    if (v && !v->null)
      l += v->integer ? std::to_string(std::llround(v->value))
                      : fmt_double(v->value);  // as summary.json
  }
  return l;
}

// What an incomplete shard set lacks: the shard indices no directory holds (when all have
// one shard count), the shards that stopped short, and the episode count.
std::string missing_shards(const std::vector<SweepIdentity>& ids,
                           const std::vector<size_t>& rows_per_dir,
                           const std::vector<std::string>& dirs, size_t merged) {
  std::string m;
  const int n = ids.front().shard_count;
  bool one_count = true;
  for (const auto& id : ids) one_count = one_count && id.shard_count == n;
  if (one_count) {
    std::set<int> present;
    for (const auto& id : ids) present.insert(id.shard_index);
    std::string absent;
    for (int i = 0; i < n; ++i)
      if (!present.count(i))
        absent += (absent.empty() ? "" : ", ") + std::to_string(i) + "/" + std::to_string(n);
    if (!absent.empty()) m += "no directory holds shard " + absent + "; ";
  }
  for (size_t d = 0; d < ids.size(); ++d)
    if (rows_per_dir[d] < ids[d].shard_episodes())
      m += dirs[d] + " (shard " + ids[d].shard() + ") has " + std::to_string(rows_per_dir[d]) +
           " of its " + std::to_string(ids[d].shard_episodes()) + " episodes (--resume it); ";
  return m + std::to_string(merged) + " of the sweep's " + std::to_string(ids.front().episodes) +
         " episodes";
}

int merge_command(const BatchOptions& o) {
  if (o.out.empty()) throw UsageError("--merge needs --out DIR");
  std::string header;
  std::map<std::pair<size_t, uint64_t>, std::string> rows;
  std::vector<SweepIdentity> ids;
  std::vector<size_t> rows_per_dir;
  for (const auto& dir : o.merge) {
    const fs::path p = fs::path(dir) / "results.csv";
    if (!fs::exists(p)) throw UsageError("--merge " + dir + ": no results.csv there");
    // Only shards of one sweep combine: the same fingerprint in every sweep.json.
    if (!fs::exists(fs::path(dir) / "sweep.json"))
      throw UsageError("--merge " + dir +
                       ": no sweep.json beside its results.csv (a hunt from before sweep "
                       "fingerprints wrote it), so it cannot be checked to be of the same sweep");
    ids.push_back(read_sweep_json(fs::path(dir) / "sweep.json"));
    if (ids.back().fingerprint != ids.front().fingerprint)
      throw UsageError(
          "--merge: " + o.merge.front() + " and " + dir +
          " hold results of different sweeps: " + identity_difference(ids.front(), ids.back()) +
          " (fingerprints " + ids.front().fingerprint + " and " + ids.back().fingerprint + ")");
    const ResultsTable t = read_results_table(read_all(p), p.string());
    if (header.empty()) header = t.header;
    if (t.header != header)
      throw UsageError(p.string() +
                       ": its columns differ from the other shards' (a different sweep?)");
    if (!t.sweep_fingerprint.empty() && t.sweep_fingerprint != ids.back().fingerprint)
      throw UsageError(p.string() + ": its rows were run by another sweep (sweep_fingerprint " +
                       t.sweep_fingerprint + ", not " + ids.back().fingerprint +
                       "): results of different experiments are never mixed");
    if (t.episodes.size() > ids.back().shard_episodes())
      throw UsageError(p.string() + " has " + std::to_string(t.episodes.size()) +
                       " rows, more than the " + std::to_string(ids.back().shard_episodes()) +
                       " episodes of its shard " + ids.back().shard() +
                       ": rows that are not episodes of the sweep");
    std::set<std::pair<size_t, uint64_t>> own;
    for (const auto& e : t.episodes) {
      const auto key = std::make_pair(e.point, e.seed);
      own.insert(key);
      const auto [it, fresh] = rows.emplace(key, e.raw);
      if (!fresh && it->second != e.raw)
        throw UsageError("--merge: grid point " + std::to_string(e.point) + ", seed " +
                         std::to_string(e.seed) + " has two different rows (" + p.string() +
                         " and an earlier directory)");
    }
    rows_per_dir.push_back(own.size());
  }
  const bool partial = rows.size() < ids.front().episodes;
  if (partial && !o.allow_partial)
    throw UsageError("--merge: an incomplete set of shards: " +
                     missing_shards(ids, rows_per_dir, o.merge, rows.size()) +
                     "; pass --allow-partial to merge what is there");
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) throw UsageError("--out " + o.out + ": " + ec.message());
  const OutputLock lock =
      OutputLock::acquire(o.out);       // no batch or other merge writes there meanwhile
  remove_stale_temps(lock);             // what a merge killed before its rename left
  std::string results = header + "\n";  // the map's order: grid point, then seed
  for (const auto& [k, line] : rows) results += line + "\n";
  // The merged directory is the whole sweep (shard 0/1): `--resume` finishes a partial one.
  SweepIdentity merged = ids.front();
  merged.shard_index = 0;
  merged.shard_count = 1;
  write_file_atomic((fs::path(o.out) / "sweep.json").string(), sweep_json(merged));
  write_file_atomic((fs::path(o.out) / "results.csv").string(), results);
  write_file_atomic((fs::path(o.out) / "aggregate.csv").string(), aggregate_csv(results));
  // As at the end of a batch, and not silenced by --quiet either.
  for (const auto& w : collapse_warnings(results)) std::cerr << "hunt batch: " << w << "\n";
  if (partial)
    std::cerr << "hunt batch: merged a partial set: "
              << missing_shards(ids, rows_per_dir, o.merge, rows.size())
              << " (`hunt batch SWEEP --resume --out " << o.out << "` runs the rest)\n";
  if (!o.quiet)
    std::cerr << "merged " << rows.size() << " episodes from " << o.merge.size()
              << " directories into " << o.out << "\n";
  return 0;
}

}  // namespace

std::string aggregate_csv(const std::string& results_csv) {
  if (first_line(results_csv).empty()) return "";
  const ResultsTable table = read_results_table(results_csv, "results.csv");
  return aggregate_table_csv(table, aggregate_points(table));
}

void validate_sweep_file(const std::string& path, const std::string& out) {
  const SweepSpec sweep = load_sweep_file(path);
  const std::vector<WorldTemplate> points = load_points(sweep);
  const std::vector<std::string> drawn = check_draws(sweep, points);
  const fs::path results = fs::path(out) / "results.csv";
  std::error_code ec;
  if (!out.empty() && fs::exists(results, ec)) {
    const std::string header = results_header(sweep, drawn);
    const std::string text = read_all(results);
    require_header(first_line(text), header, results);
    const SweepIdentity id = sweep_identity(sweep, points, header, 0, 1);
    require_same_sweep(out, id);
    const ResultsSchema schema = schema_of(sweep, id.fingerprint);
    read_results_table(text, results.string(), &schema);
  }
}

fs::path sweep_results_dir(const fs::path& parent, const SweepSpec& sweep) {
  return output_child(parent, sweep.name, "the sweep's name");
}

fs::path sweep_results_dir(const fs::path& parent, const std::string& sweep_file) {
  return sweep_results_dir(parent, load_sweep_file(sweep_file));
}

void parse_shard(const std::string& text, int& index, int& count) {
  const size_t slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("");
    size_t a = 0, b = 0;
    index = std::stoi(text.substr(0, slash), &a);
    count = std::stoi(text.substr(slash + 1), &b);
    if (a != slash || b != text.size() - slash - 1) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw UsageError("--shard " + text + ": expected I/N with integers, e.g. 0/4");
  }
  if (count < 1 || index < 0 || index >= count)
    throw UsageError("--shard " + text + ": need 0 <= I < N");
}

static int batch_run(const BatchOptions& o);

int batch_command(const BatchOptions& o) {
  if (!o.merge.empty()) return merge_command(o);
  try {
    return batch_run(o);
  } catch (const StoppedWhileChecking&) {
    std::cerr << "hunt batch: interrupted while checking the sweep's grid points; nothing was "
                 "written\n";
    return 130;
  }
}

static int batch_run(const BatchOptions& o) {
  const SweepSpec sweep = load_sweep_file(o.sweep);
  if (o.dry_run) {
    // Every point and draw checked as a batch would, one point at a time: a dry run of the
    // 10^6 points kMaxGridPoints allows holds one world, not a million.
    std::vector<std::string> drawn;
    std::set<std::string> seen;
    std::vector<RandomizeEntry> first_entries;
    visit_points(
        sweep,
        [&](size_t p, WorldTemplate&& w) {
          check_point_draws(sweep, p, w, drawn, seen);
          if (p == 0) first_entries = w.entries();
        },
        o.stop);
    const size_t per_shard = (sweep.episode_count() + static_cast<size_t>(o.shard_count) - 1 -
                              static_cast<size_t>(o.shard_index)) /
                             static_cast<size_t>(o.shard_count);
    std::cout << "sweep " << sweep.name << " (" << sweep.source << "): OK\n  world " << sweep.world
              << "\n  " << sweep.point_count() << " grid points x " << sweep.seeds.size()
              << " seeds = " << sweep.episode_count() << " episodes";
    if (o.shard_count > 1)
      std::cout << "; shard " << o.shard_index << "/" << o.shard_count << ": " << per_shard;
    std::cout << "\n";
    for (const auto& k : sweep.keys()) std::cout << "  swept: " << k << "\n";
    for (const auto& r : sweep.record)
      std::cout << "  recorded: " << r.text
                << (r.optional ? " (empty where the grid point does not write it)" : "") << "\n";
    for (const auto& e : first_entries)
      std::cout << "  drawn per seed: " << e.key << " " << e.text << " (" << e.location() << ")\n";
    if (!drawn.empty())
      std::cout << "  " << drawn.size() << " drawn value" << (drawn.size() == 1 ? "" : "s")
                << " per episode (random:... columns)\n";
    return 0;
  }
  const std::vector<WorldTemplate> specs =
      load_points(sweep, o.stop);                                    // validates everything first
  const std::vector<std::string> drawn = check_draws(sweep, specs);  // every drawn world too
  const fs::path out = o.out.empty() ? sweep_results_dir("out", sweep) : fs::path(o.out);
  const fs::path results_path = out / "results.csv";
  const std::string header = results_header(sweep, drawn);
  const SweepIdentity identity = sweep_identity(sweep, specs, header, o.shard_index, o.shard_count);

  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out))
    throw UsageError("--out " + out.string() + ": cannot create the output directory");
  // One writer per directory, taken before looking at what is there: a second run or shard
  // into it is refused (exit 2) rather than interleaving its rows with this one's.
  const OutputLock lock = OutputLock::acquire(out.string());
  // Temporaries a killed batch left, here and in traces/*/ (their processes are gone: we hold the
  // lock).
  remove_stale_temps(lock, /*recursive=*/true);

  // Which episodes are already done (--resume), repairing a torn last row.
  const ResultsSchema schema = schema_of(sweep, identity.fingerprint);
  std::set<std::pair<size_t, uint64_t>> done;
  if (fs::exists(results_path, ec)) {
    if (!o.resume) throw UsageError(results_path.string() + " already exists: " + o.existing_hint);
    const std::string text = read_all(results_path);
    refuse_other_sweep(out, identity);  // another sweep's folder: named, whatever its columns
    require_header(first_line(text), header, results_path);  // the columns: an older file
    require_same_sweep(out, identity);                       // then only this sweep's own rows
    const ResultsTable t = read_results_table(text, results_path.string(), &schema);
    for (const auto& e : t.episodes) done.insert({e.point, e.seed});
    if (t.complete_bytes < text.size())
      fs::resize_file(results_path, t.complete_bytes);  // a torn row
  } else {
    // The identity first: a results.csv never exists without the sweep.json that names it.
    write_file_atomic((out / "sweep.json").string(), sweep_json(identity));
    AtomicFile f(results_path.string());
    f.write(header + "\n");
    f.commit();
  }

  // The episodes of this shard still to run, in canonical order.
  struct Job {
    size_t point;
    uint64_t seed;
  };
  std::vector<Job> jobs;
  const size_t S = sweep.seeds.size();
  for (size_t e = 0; e < sweep.episode_count(); ++e) {
    if (static_cast<int>(e % static_cast<size_t>(o.shard_count)) != o.shard_index) continue;
    const Job j{e / S, sweep.seeds[e % S]};
    if (!done.count({j.point, j.seed})) jobs.push_back(j);
  }

  // --traces: the episodes' traces, summaries and worlds together may take the free space
  // of DIR when the batch starts, or --max-bytes (results.csv's rows are not counted).
  std::optional<ByteBudget> budget;
  if (o.traces) budget.emplace(output_budget(out.string(), o.max_bytes));

  const int fd = ::open(results_path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot append to " + results_path.string());
  std::mutex write_mu;
  Progress progress(jobs.size(), o.progress_tty, o.quiet);
  std::atomic<size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr failure;

  // What the caller's signals asked (output/interrupts.h); none when it gives no flags.
  StopFlags no_stop;
  StopFlags& stop = o.stop ? *o.stop : no_stop;

  auto worker = [&] {
    for (;;) {
      if (stop.interrupted.load() || failed.load()) return;
      const size_t k = next.fetch_add(1);
      if (k >= jobs.size()) return;
      const Job& j = jobs[k];
      try {
        // Each episode has its own copy and engine; its trajectory's fingerprint comes with r
        // (run_episode records it in front of the trace writer).
        const WorldSpec spec = episode_world(specs[j.point], j.seed);
        EpisodeResult r;
        if (o.traces) {
          const fs::path dir =
              out / "traces" / ("p" + std::to_string(j.point) + "_s" + std::to_string(j.seed));
          const EpisodeColumns cols = episode_columns(spec);
          // One trace at most the cap of a run's (recording/trace_budget.h), and all within the
          // budget.
          const uint64_t limit = check_trace_fits(
              trace_size_bound(spec, cols.team.size(), cols.evader.size(), false), budget->limit(),
              out.string(), kMaxTraceBytes, o.max_bytes && *o.max_bytes == budget->limit());
          fs::create_directories(dir);
          AtomicFile trace((dir / "trace.csv").string());
          TraceWriter w(trace, cols.team, cols.evader);
          w.set_byte_limit(limit);
          w.set_budget(&*budget);
          ShapesWriter shapes(dir / "shapes.csv", &*budget);
          FanWriter fan(dir / "fan.csv", &*budget);
          ChainRecorder geometry(&shapes, &fan);
          ChainRecorder both(&w, &geometry);
          r = run_episode(spec, &both, &stop.abandon);
          if (r.outcome == Outcome::Running) return;  // abandoned: no trace, no row
          const std::string summary = summary_json(spec, r, !o.reproducible);
          // The episode's own world (set:, grid values and draws applied), as `hunt run`
          // writes it: `hunt view` and a re-run need nothing else.
          const std::string world = world_to_yaml(spec, &strategy_catalog());
          budget->take(summary.size() + world.size(),
                       (dir / "summary.json").string() + " and world.yaml");
          shapes.finish();
          fan.finish();
          trace.commit();
          shapes.commit();
          fan.commit();
          write_file_atomic((dir / "summary.json").string(), summary);
          write_file_atomic((dir / "world.yaml").string(), world);
        } else {
          r = run_episode(spec, nullptr, &stop.abandon);
          if (r.outcome == Outcome::Running) return;  // abandoned: no row
        }
        const std::string line = result_line(sweep, drawn, j.point, j.seed, spec, r,
                                             identity.fingerprint, o.reproducible);
        {
          std::lock_guard<std::mutex> lock(write_mu);
          // One write() per row: a crash loses at most the in-flight episodes.
          const std::string row = line + "\n";
          if (::write(fd, row.data(), row.size()) != static_cast<ssize_t>(row.size()))
            throw std::runtime_error("cannot write " + results_path.string());
        }
        progress.done_one(r.outcome == Outcome::Captured || r.outcome == Outcome::GoalReached);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(write_mu);
        if (!failed.exchange(true)) failure = std::current_exception();
        return;
      }
    }
  };

  const int n_threads =
      std::max(1, o.jobs > 0 ? o.jobs : static_cast<int>(std::thread::hardware_concurrency()));
  const int started = std::min<int>(n_threads, static_cast<int>(std::max<size_t>(1, jobs.size())));
  std::atomic<int> active{started};
  std::vector<std::thread> threads;
  for (int t = 0; t < started; ++t)
    threads.emplace_back([&] {
      worker();
      active.fetch_sub(1);
    });
  {
    // Progress: redraw often on a terminal, a plain line every 10 s otherwise.
    const auto period =
        progress.tty() ? std::chrono::milliseconds(200) : std::chrono::milliseconds(10000);
    auto last = std::chrono::steady_clock::now();
    while (active.load() > 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (std::chrono::steady_clock::now() - last >= period) {
        progress.print(false);
        last = std::chrono::steady_clock::now();
      }
    }
  }
  for (auto& th : threads) th.join();
  ::fsync(fd);
  ::close(fd);
  progress.print(true);
  if (failed.load()) {
    // A world only the run can find bad (a teleport onto a robot) stays exit 2 and located.
    try {
      std::rethrow_exception(failure);
    } catch (const InputError&) {
      throw;
    } catch (const OutputBudgetError& e) {  // exit 2: the rows written stay, --resume goes on
      throw OutputBudgetError(std::string(e.what()) + "; the episodes done are in " +
                              results_path.string() + ": " + o.resume_hint);
    } catch (const UsageError& e) {  // a trace that cannot fit (recording/trace_budget.h)
      throw UsageError(std::string(e.what()) + "; the episodes done are in " +
                       results_path.string() + ": " + o.resume_hint);
    } catch (const std::exception& e) {
      throw std::runtime_error(std::string("an episode failed: ") + e.what());
    }
  }

  // Canonical results.csv (sorted by grid point and seed, read back from disk: memory
  // stays flat while the episodes run), and the aggregate of everything done so far.
  const ResultsTable written =
      read_results_table(read_all(results_path), results_path.string(), &schema);
  const std::string results = canonical_results(written);
  const bool interrupted = stop.interrupted.load();
  if (!interrupted) write_file_atomic(results_path.string(), results);
  write_file_atomic((out / "aggregate.csv").string(), aggregate_csv(results));
  // Not silenced by --quiet: a warning about the results, not progress.
  for (const auto& w : collapse_warnings(results)) std::cerr << "hunt batch: " << w << "\n";
  if (interrupted) {
    std::cerr << "hunt batch: interrupted; " << written.episodes.size() << " episodes are in "
              << results_path.string() << " — " << o.resume_hint << "\n";
    return 130;
  }
  if (!o.quiet)
    std::cerr << "hunt batch: " << written.episodes.size() << " episodes in "
              << results_path.string() << " and " << (out / "aggregate.csv").string() << "\n";
  return 0;
}

}  // namespace hunt
