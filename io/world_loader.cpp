#include "hunt/world_loader.h"

#include "io/yaml_document.h"
#include "engine/did_you_mean.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <cstdint>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <unordered_map>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include "engine/convex_polygon.h"
#include "hunt/limits.h"
#include "hunt/notices.h"
#include "hunt/plugin_loader.h"
#include "engine/simulation.h"
#include "io/randomize_reader.h"
#include "io/yaml_overrides.h"
#include "physics/uniform_grid.h"

namespace hunt {

// ---------------------------------------------------------------------------------------
// Text checks and YAML parsing live in io/yaml_document.cpp (shared with sweep files).

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// ---------------------------------------------------------------------------------------
// Locations: every node knows its key path and where it was written

// The file (ov < 0) or the ov-th override, and a 1-based line and column in it.
struct Loc {
  int ov = -1;
  int line = 1, col = 1;
};

// A node being converted, with its key path and location.
struct Val {
  YAML::Node node;
  std::string path;
  Loc loc;
};

std::string clip(const std::string& s) { return s.size() <= 40 ? s : s.substr(0, 37) + "..."; }

// How a node reads in "expected X, got Y".
std::string describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsScalar()) return (n.Tag() == "!" ? "the string '" : "'") + clip(n.Scalar()) + "'";
  if (n.IsSequence()) {
    const size_t k = n.size();
    return "a list of " + std::to_string(k) + (k == 1 ? " item" : " items");
  }
  return "a map";
}

std::string join(const std::vector<std::string>& words) {
  std::string s;
  for (const auto& w : words) s += (s.empty() ? "" : ", ") + w;
  return s;
}

std::string fmt(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

// A value written over a read tree without changing it: the drawn values of one episode,
// so that the tree is read once per world and shared by every draw.
struct Patch {
  std::string path;      // where the value sits
  std::string parent;    // the path of the map holding it (for created keys)
  std::string key;       // its key there
  bool created = false;  // a key that map does not have
  YAML::Node node;
};

class Ctx {
 public:
  Ctx(std::string source, const StrategyCatalog& catalog)
      : source_(std::move(source)), catalog_(catalog) {}

  const StrategyCatalog& catalog() const { return catalog_; }
  // The strategy names the file itself writes (team.strategy, evader.strategy), before any
  // override: an override naming another one is a swap (read_strategy).
  std::map<std::string, std::string>& file_names() { return file_names_; }
  const std::string* file_name(const std::string& path) const {
    const auto it = file_names_.find(path);
    return it == file_names_.end() ? nullptr : &it->second;
  }
  std::vector<Override>& overrides() { return overrides_; }
  std::vector<Patch>& patches() { return patches_; }
  const std::vector<Patch>& patches() const { return patches_; }
  // The obstacles of a conversion of this tree that no patch touches (a draw whose values
  // all lie outside `obstacles`, a template whose overrides do): convert takes them instead
  // of reading the list again, which is most of a draw's time in a cluttered world. Reading
  // is a function of the tree, so they are what it would read.
  const std::vector<Obstacle>* same_obstacles = nullptr;

  [[noreturn]] void fail(const Loc& loc, const std::string& key, const std::string& problem) const {
    throw InputError(file_of(loc), loc.line, loc.col, key, problem);
  }
  [[noreturn]] void fail(const Val& v, const std::string& problem) const {
    fail(v.loc, v.path, problem);
  }

  // The file a location is in: the world file, or the `--set` argument that wrote it.
  std::string file_of(const Loc& loc) const {
    return loc.ov < 0 ? source_ : overrides_[loc.ov].origin();
  }

  Val root(const YAML::Node& node) const { return {node, "", mark_loc(-1, node.Mark(), Loc{})}; }

  // A map value; key_mark stands in for values without a useful mark (null values).
  Val child(const Val& parent, const std::string& key, const YAML::Node& tree_node,
            const YAML::Mark& key_mark) const {
    const std::string path = key_path_join(parent.path, key);
    const YAML::Node& node = patched(path, tree_node);
    const YAML::Mark m = node.IsNull() || node.Mark().is_null() ? key_mark : node.Mark();
    return {node, path, resolve(parent.loc, path, m, false)};
  }
  Val element(const Val& parent, size_t i, const YAML::Node& tree_node) const {
    const std::string path = key_path_index(parent.path, i);
    const YAML::Node& node = patched(path, tree_node);
    return {node, path, resolve(parent.loc, path, node.Mark(), false)};
  }
  Loc key_loc(const Val& parent, const std::string& key, const YAML::Mark& key_mark) const {
    return resolve(parent.loc, key_path_join(parent.path, key), key_mark, true);
  }

 private:
  Loc mark_loc(int ov, const YAML::Mark& m, const Loc& fallback) const {
    if (m.is_null()) return fallback;
    if (ov < 0) return {ov, m.line + 1, m.column + 1};
    // VALUE's first line sits after "KEY=" in the override text.
    const int col = m.line == 0 ? overrides_[ov].value_column + m.column : m.column + 1;
    return {ov, m.line + 1, col};
  }

  const YAML::Node& patched(const std::string& path, const YAML::Node& tree_node) const {
    for (const auto& p : patches_)
      if (p.path == path) return p.node;
    return tree_node;
  }

  // The latest writer of `path` wins: an override whose value sits exactly there, one
  // that created the key, or whoever wrote the parent.
  Loc resolve(const Loc& parent, const std::string& path, const YAML::Mark& m, bool for_key) const {
    enum { Inherit, Exact, Created } how = Inherit;
    int who = parent.ov, created_col = 1;
    for (int i = 0; i < static_cast<int>(overrides_.size()); ++i) {
      if (i < who) continue;  // replaced by a later writer of an ancestor
      const Override& ov = overrides_[i];
      if (ov.path == path) {
        how = Exact, who = i;
        continue;
      }
      for (const auto& [p, col] : ov.created)
        if (p == path) how = Created, who = i, created_col = col;
    }
    switch (how) {
      case Exact:
        if (for_key) return {who, 1, overrides_[who].key_column()};
        return mark_loc(who, m, Loc{who, 1, overrides_[who].value_column});
      case Created:
        return {who, 1, created_col};
      case Inherit:
        break;
    }
    return mark_loc(who, m, parent);
  }

  std::string source_;
  const StrategyCatalog& catalog_;
  std::map<std::string, std::string> file_names_;
  std::vector<Override> overrides_;
  std::vector<Patch> patches_;
};

std::string unknown_problem(const std::string& key, const std::vector<std::string>& allowed,
                            const std::string& noun, const std::string& owner) {
  std::string s = "unknown " + noun + " '" + key + "'" + owner;
  const std::string guess = did_you_mean(key, allowed);
  if (!guess.empty()) return s + ", did you mean '" + guess + "'?";
  if (allowed.empty()) return s + " (there are none)";
  return s + " (expected one of: " + join(allowed) + ")";
}

// A map whose keys have been checked: scalar, unique and among `allowed`.
class MapReader {
 public:
  MapReader(const Ctx& ctx, const Val& v, const std::vector<std::string>& allowed,
            const std::string& noun = "key", const std::string& owner = "")
      : ctx_(ctx), self_(v) {
    if (!v.node.IsMap()) ctx.fail(v, "expected a map, got " + describe(v.node));
    for (auto it = v.node.begin(); it != v.node.end(); ++it) {
      // Copies: the iterator hands out a temporary pair.
      const YAML::Node k = it->first;
      if (!k.IsScalar()) {
        ctx.fail(ctx.key_loc(v, "?", k.Mark()), v.path,
                 "keys must be plain names, got " + describe(k) + " as a key");
      }
      const std::string key = k.Scalar();
      const Loc kloc = ctx.key_loc(v, key, k.Mark());
      const std::string path = key_path_join(v.path, key);
      for (const auto& e : entries_)
        if (e.key == key) {
          std::string where;
          if (e.key_loc.ov == kloc.ov)
            where = " (first at " + std::to_string(e.key_loc.line) + ":" +
                    std::to_string(e.key_loc.col) + ")";
          ctx.fail(kloc, path, "duplicate key '" + key + "'" + where);
        }
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
        ctx.fail(kloc, path, unknown_problem(key, allowed, noun, owner));
      entries_.push_back({key, kloc, ctx.child(v, key, it->second, k.Mark())});
    }
    // Keys a draw adds to this map.
    for (const auto& p : ctx.patches()) {
      if (!p.created || p.parent != v.path) continue;
      const Loc kloc = ctx.key_loc(v, p.key, YAML::Mark::null_mark());
      if (std::find(allowed.begin(), allowed.end(), p.key) == allowed.end())
        ctx.fail(kloc, p.path, unknown_problem(p.key, allowed, noun, owner));
      entries_.push_back({p.key, kloc, ctx.child(v, p.key, p.node, YAML::Mark::null_mark())});
    }
  }

  struct Entry {
    std::string key;
    Loc key_loc;
    Val val;
  };

  const Val& self() const { return self_; }
  const std::vector<Entry>& entries() const { return entries_; }
  const Val* find(const std::string& key) const {
    for (const auto& e : entries_)
      if (e.key == key) return &e.val;
    return nullptr;
  }
  // Optional sections may be written with no value (`events:`): same as absent.
  const Val* find_section(const std::string& key) const {
    const Val* v = find(key);
    return v && v->node.IsNull() ? nullptr : v;
  }
  const Val& require(const std::string& key) const {
    if (const Val* v = find(key)) return *v;
    ctx_.fail(self_.loc, key_path_join(self_.path, key), "missing required key '" + key + "'");
  }

 private:
  const Ctx& ctx_;
  Val self_;
  std::vector<Entry> entries_;
};

// ---------------------------------------------------------------------------------------
// Scalars

enum class NumberParse { Ok, NotANumber, NonFinite, OutOfRange };

// YAML 1.2 core-schema decimal spellings; infinities and NaN are recognised only to be
// refused with a clear message.
NumberParse parse_number(const std::string& s, double& out) {
  std::string t = s;
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) t = t.substr(1);
  const std::string lt = lower(t);
  if (lt == ".inf" || lt == ".nan" || lt == "inf" || lt == "nan" || lt == "infinity")
    return NumberParse::NonFinite;
  // digits [. digits] [e [sign] digits], with at least one mantissa digit
  size_t i = 0, mantissa = 0;
  while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i, ++mantissa;
  if (i < t.size() && t[i] == '.') {
    ++i;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i, ++mantissa;
  }
  if (mantissa == 0) return NumberParse::NotANumber;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    const size_t exp_start = i;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i;
    if (i == exp_start) return NumberParse::NotANumber;
  }
  if (i != t.size()) return NumberParse::NotANumber;
  const std::string digits = s[0] == '+' ? s.substr(1) : s;
  const auto res = std::from_chars(digits.data(), digits.data() + digits.size(), out);
  if (res.ec == std::errc::result_out_of_range || !std::isfinite(out))
    return NumberParse::OutOfRange;
  return res.ec == std::errc() ? NumberParse::Ok : NumberParse::NotANumber;
}

double read_number(const Ctx& ctx, const Val& v) {
  // A quoted "2.5" is a string in YAML; accepting it would hide a type error.
  if (!v.node.IsScalar() || v.node.Tag() == "!")
    ctx.fail(v, "expected a number, got " + describe(v.node));
  double x = 0.0;
  switch (parse_number(v.node.Scalar(), x)) {
    case NumberParse::Ok:
      return x;
    case NumberParse::NonFinite:
      ctx.fail(v, "non-finite number '" + v.node.Scalar() + "' is not allowed");
    case NumberParse::OutOfRange:
      ctx.fail(v, "number '" + clip(v.node.Scalar()) + "' is out of range");
    case NumberParse::NotANumber:
      break;
  }
  ctx.fail(v, "expected a number, got " + describe(v.node));
}

double read_positive(const Ctx& ctx, const Val& v) {
  const double x = read_number(ctx, v);
  if (!(x > 0.0)) ctx.fail(v, "must be > 0, got " + v.node.Scalar());
  return x;
}

// A number in [lo, hi], the range of the engine limit named `limit` (include/hunt/limits.h).
double read_limited(const Ctx& ctx, const Val& v, double lo, double hi, const std::string& limit) {
  const double x = read_number(ctx, v);
  if (!(x >= lo && x <= hi))
    ctx.fail(v, "must be in [" + fmt(lo) + ", " + fmt(hi) + "] (engine limit " + limit + "), got " +
                    v.node.Scalar());
  return x;
}

double read_coordinate(const Ctx& ctx, const Val& v) {
  return read_limited(ctx, v, -limits::kMaxCoordinate, limits::kMaxCoordinate, "kMaxCoordinate");
}

// A radius, side or half wheel base: > 0, then within [kMinSize, kMaxLength].
double read_size(const Ctx& ctx, const Val& v) {
  read_positive(ctx, v);
  if (read_number(ctx, v) < limits::kMinSize)
    ctx.fail(v, "must be at least " + fmt(limits::kMinSize) +
                    " (engine limit kMinSize, Box2D's "
                    "contact skin), got " +
                    v.node.Scalar());
  return read_limited(ctx, v, limits::kMinSize, limits::kMaxLength, "kMaxLength");
}

// An angle in degrees, bounded, converted to radians.
double read_angle_deg(const Ctx& ctx, const Val& v) {
  const double rad =
      deg2rad(read_limited(ctx, v, -limits::kMaxAngleDeg, limits::kMaxAngleDeg, "kMaxAngleDeg"));
  if (!std::isfinite(rad)) ctx.fail(v, "is not finite in radians");
  return rad;
}

int read_int(const Ctx& ctx, const Val& v, int lo, int hi) {
  const double x = read_number(ctx, v);
  if (x != std::floor(x)) ctx.fail(v, "expected a whole number, got " + v.node.Scalar());
  if (hi == INT_MAX && x > hi)
    ctx.fail(v, "is too large (at most " + std::to_string(INT_MAX) + "), got " + v.node.Scalar());
  if (x < lo || x > hi) {
    const std::string range = hi == INT_MAX
                                  ? ">= " + std::to_string(lo)
                                  : "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    ctx.fail(v, "must be " + range + ", got " + v.node.Scalar());
  }
  return static_cast<int>(x);
}

uint64_t read_seed(const Ctx& ctx, const Val& v) {
  const double x = read_number(ctx, v);
  const std::string& s = v.node.Scalar();
  if (x != std::floor(x) || x < 0) ctx.fail(v, "expected a non-negative integer, got " + s);
  // Exact for plain digits up to 2^64-1; other spellings (1e3) go through double.
  uint64_t seed = 0;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), seed);
  if (res.ec == std::errc() && res.ptr == s.data() + s.size()) return seed;
  if (x >= 18446744073709551616.0) ctx.fail(v, "seed is too large (max 2^64 - 1), got " + s);
  return static_cast<uint64_t>(x);
}

std::string read_string(const Ctx& ctx, const Val& v) {
  if (!v.node.IsScalar()) ctx.fail(v, "expected a string, got " + describe(v.node));
  return v.node.Scalar();
}

std::vector<Val> read_list(const Ctx& ctx, const Val& v, const std::string& of) {
  if (!v.node.IsSequence()) ctx.fail(v, "expected a list of " + of + ", got " + describe(v.node));
  std::vector<Val> out;
  for (size_t i = 0; i < v.node.size(); ++i) out.push_back(ctx.element(v, i, v.node[i]));
  return out;
}

// A list of at most `most` items (the engine limit `limit`), checked before any is read.
std::vector<Val> read_list_at_most(const Ctx& ctx, const Val& v, const std::string& of, size_t most,
                                   const std::string& limit) {
  if (v.node.IsSequence() && v.node.size() > most)
    ctx.fail(v, std::to_string(v.node.size()) + " " + of + ", more than " + std::to_string(most) +
                    " (engine limit " + limit + ")");
  return read_list(ctx, v, of);
}

// Exactly n numbers written as a list; `shape` spells them for the message ("[x, y]").
std::vector<double> read_numbers(const Ctx& ctx, const Val& v, size_t n, const std::string& shape) {
  const std::string want = "expected " + std::to_string(n) + " numbers " + shape + ", got ";
  if (!v.node.IsSequence()) ctx.fail(v, want + describe(v.node));
  if (v.node.size() != n) ctx.fail(v, want + std::to_string(v.node.size()));
  std::vector<double> out;
  for (size_t i = 0; i < n; ++i) out.push_back(read_number(ctx, ctx.element(v, i, v.node[i])));
  return out;
}

// A position: both coordinates within kMaxCoordinate.
Vec2 read_vec2(const Ctx& ctx, const Val& v) {
  read_numbers(ctx, v, 2, "[x, y]");
  return {read_coordinate(ctx, ctx.element(v, 0, v.node[0])),
          read_coordinate(ctx, ctx.element(v, 1, v.node[1]))};
}

Pose read_pose(const Ctx& ctx, const Val& v) {
  read_numbers(ctx, v, 3, "[x, y, heading_deg]");
  return {Vec2(read_coordinate(ctx, ctx.element(v, 0, v.node[0])),
               read_coordinate(ctx, ctx.element(v, 1, v.node[1]))),
          read_angle_deg(ctx, ctx.element(v, 2, v.node[2]))};
}

Kinematics read_kinematics(const Ctx& ctx, const Val& v) {
  const std::string s = read_string(ctx, v);
  const std::vector<std::string> names{"step", "omni", "differential"};
  if (s == "step") return Kinematics::Step;
  if (s == "omni") return Kinematics::Omni;
  if (s == "differential") return Kinematics::Differential;
  ctx.fail(v, unknown_problem(s, names, "kinematics", ""));
}

SensorModel read_sensor_model(const Ctx& ctx, const Val& v) {
  const std::string s = read_string(ctx, v);
  if (s == "exact") return SensorModel::Exact;
  if (s == "rays") return SensorModel::Rays;
  ctx.fail(v, unknown_problem(s, {"exact", "rays"}, "sensor model", ""));
}

// ---------------------------------------------------------------------------------------
// Strategies and their parameters

std::string range_text(const ParamInfo& p) {
  const bool has_lo = std::isfinite(p.lo), has_hi = std::isfinite(p.hi);
  if (has_lo && has_hi)
    return std::string("in ") + (p.lo_open ? "(" : "[") + fmt(p.lo) + ", " + fmt(p.hi) +
           (p.hi_open ? ")" : "]");
  if (has_lo) return (p.lo_open ? "> " : ">= ") + fmt(p.lo);
  return (p.hi_open ? "< " : "<= ") + fmt(p.hi);
}

double read_param(const Ctx& ctx, const Val& v, const ParamInfo& p) {
  if (p.type == ParamInfo::Type::Bool) {
    const std::string s = v.node.IsScalar() && v.node.Tag() != "!" ? v.node.Scalar() : "";
    if (s == "true" || s == "True" || s == "TRUE") return 1.0;
    if (s == "false" || s == "False" || s == "FALSE") return 0.0;
    ctx.fail(v, "expected true or false, got " + describe(v.node));
  }
  const double x = read_number(ctx, v);
  const std::string& s = v.node.Scalar();
  if (p.type == ParamInfo::Type::Integer && x != std::floor(x))
    ctx.fail(v, "expected a whole number, got " + s);
  const bool above = p.above(x);
  if (p.below(x) || above) {
    // A strategy whose range stops at an engine limit (Q at kMaxDirections) says so.
    const bool at_limit =
        above && p.type == ParamInfo::Type::Integer && p.hi == limits::kMaxDirections;
    ctx.fail(v, "must be " + range_text(p) + (at_limit ? " (engine limit kMaxDirections)" : "") +
                    ", got " + s);
  }
  // The engine's limits on top of the strategy's own range.
  if (p.name == NoiseModel::kSlipKey && x > limits::kMaxSlipSigma)
    ctx.fail(v, "must be at most " + fmt(limits::kMaxSlipSigma) +
                    " (engine limit kMaxSlipSigma: wheel travel 1 + N(0, sigma)), got " + s);
  if (p.name == NoiseModel::kSenseKey && x > limits::kMaxSenseSigma)
    ctx.fail(v, "must be at most " + fmt(limits::kMaxSenseSigma) +
                    " (engine limit kMaxSenseSigma), got " + s);
  if (p.type == ParamInfo::Type::Integer && std::abs(x) > limits::kMaxIntegerParam)
    ctx.fail(v, "must be at most " + fmt(limits::kMaxIntegerParam) +
                    " in magnitude (engine limit kMaxIntegerParam), got " + s);
  if (std::abs(x) > limits::kMaxParamMagnitude)
    ctx.fail(v, "must be at most " + fmt(limits::kMaxParamMagnitude) +
                    " in magnitude (engine limit kMaxParamMagnitude), got " + s);
  if (p.multiple_of > 0.0) {
    const double q = x / p.multiple_of;
    if (std::abs(q - std::round(q)) > 1e-9)
      ctx.fail(v, "must be a multiple of " + fmt(p.multiple_of) + ", got " + s);
  }
  return x;
}

struct StrategyRead {
  StrategySpec spec;
  const StrategyInfo* info = nullptr;
  Val name_val;
  std::map<std::string, Val> param_vals;  // where each parameter the file sets is written
};

// A strategy swap (`--strategy X`, a sweep's team.strategy value: an override naming another
// strategy than the file's) keeps only the parameters X declares (`declared`): those of the
// `params` map written before the swap, for the strategy it replaced, are returned, to be left
// out, and named in a notice. Those written after it are the user's for X, checked as usual.
std::vector<std::string> swapped_out(const Ctx& ctx, const StrategyRead& r, const Val& params,
                                     const std::vector<std::string>& declared) {
  const std::string* file_name = ctx.file_name(r.name_val.path);
  if (!params.node.IsMap() || r.name_val.loc.ov < 0 || !file_name || *file_name == r.spec.name)
    return {};
  std::vector<std::string> dropped;
  for (auto it = params.node.begin(); it != params.node.end(); ++it) {
    if (!it->first.IsScalar()) continue;
    const std::string key = it->first.Scalar();
    const Val v = ctx.child(params, key, it->second, it->first.Mark());
    if (v.loc.ov < r.name_val.loc.ov &&
        std::find(declared.begin(), declared.end(), key) == declared.end())
      dropped.push_back(key);
  }
  if (dropped.empty()) return dropped;
  std::string by = ctx.file_of(r.name_val.loc);  // "--set team.strategy=X" (or a sweep's value)
  if (by.rfind("--set ", 0) == 0) by = by.substr(6);
  const std::string kind = r.info->kind == StrategyInfo::Kind::Team ? "team" : "evader";
  notice(by + ": " + kind + " strategy '" + r.spec.name + "' does not declare " + join(dropped) +
         " of " + params.path + " (" + ctx.file_of(params.loc) + "): left out, as " +
         (dropped.size() == 1 ? "it belongs" : "they belong") + " to the strategy it replaced");
  return dropped;
}

// `strategy` and `params` of a map (team, or the evader's).
StrategyRead read_strategy(const Ctx& ctx, const MapReader& m, StrategyInfo::Kind kind) {
  const std::string kind_name = kind == StrategyInfo::Kind::Team ? "team" : "evader";
  StrategyRead r;
  r.name_val = m.require("strategy");
  r.spec.name = read_string(ctx, r.name_val);
  r.info = ctx.catalog().find(kind, r.spec.name);
  if (!r.info)
    ctx.fail(r.name_val,
             unknown_problem(r.spec.name, ctx.catalog().names(kind), kind_name + " strategy", ""));
  for (const auto& p : r.info->params) r.spec.params[p.name] = p.default_value;
  if (const Val* pv = m.find_section("params")) {
    std::vector<std::string> names;
    for (const auto& p : r.info->params) names.push_back(p.name);
    const std::vector<std::string> dropped = swapped_out(ctx, r, *pv, names);
    names.insert(names.end(), dropped.begin(), dropped.end());  // passed over, not read
    const MapReader pm(ctx, *pv, names, "parameter",
                       " of " + kind_name + " strategy '" + r.spec.name + "'");
    for (const auto& e : pm.entries()) {
      if (std::find(dropped.begin(), dropped.end(), e.key) != dropped.end()) continue;
      r.spec.params[e.key] = read_param(ctx, e.val, *r.info->param(e.key));
      r.param_vals.emplace(e.key, e.val);
    }
  }
  return r;
}

// `plugins: [PATH, ...]`: each loaded before the strategies are read (a relative path is taken
// from the folder of the file that writes it; from the current directory for --set).
std::vector<std::string> read_plugins(const Ctx& ctx, const Val& v) {
  std::vector<std::string> out;
  for (const Val& item :
       read_list_at_most(ctx, v, "plugin paths", limits::kMaxPlugins, "kMaxPlugins")) {
    const std::string given = read_string(ctx, item);
    if (given.empty()) ctx.fail(item, "an empty path (a plugin is a shared library's path)");
    std::filesystem::path p(given);
    if (p.is_relative() && item.loc.ov < 0 && !ctx.file_of(item.loc).empty())
      p = std::filesystem::path(ctx.file_of(item.loc)).parent_path() / p;
    try {
      out.push_back(load_plugin(p.string()).path);
    } catch (const PluginError& e) {
      ctx.fail(item, e.reason());
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// Agents

const std::vector<std::string> kPhysicalKeys{"radius",     "max_step", "sensing_range",
                                             "kinematics", "v_max",    "b"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// Reads the physical keys present in `m` over `a` (which holds the defaults).
void read_physical(const Ctx& ctx, const MapReader& m, AgentSpec& a) {
  if (const Val* v = m.find("radius")) a.radius = read_size(ctx, *v);
  if (const Val* v = m.find("max_step")) {
    read_positive(ctx, *v);
    a.max_step = read_limited(ctx, *v, 0.0, limits::kMaxStepLength,
                              "kMaxStepLength, Box2D's b2_maxTranslation");
  }
  if (const Val* v = m.find("sensing_range")) {
    read_positive(ctx, *v);
    a.sensing_range = read_limited(ctx, *v, 0.0, limits::kMaxLength, "kMaxLength");
  }
  if (const Val* v = m.find("kinematics")) a.kinematics = read_kinematics(ctx, *v);
  if (const Val* v = m.find("v_max")) a.v_max = read_positive(ctx, *v);
  if (const Val* v = m.find("b")) a.b = read_size(ctx, *v);
}

// The bounds that make sense only for a resolved agent (defaults included); dt is the
// world's, for the distance v_max covers in one tick.
void check_kinematics_needs(const Ctx& ctx, const MapReader& m, const AgentSpec& a, double dt) {
  const std::string k = to_string(a.kinematics);
  if (a.kinematics != Kinematics::Step && !(a.v_max > 0.0))
    ctx.fail(m.self().loc, key_path_join(m.self().path, "v_max"),
             "kinematics '" + k + "' needs v_max > 0 (here or in robot_defaults)");
  if (a.kinematics == Kinematics::Differential && !(a.b > 0.0))
    ctx.fail(m.self().loc, key_path_join(m.self().path, "b"),
             "kinematics 'differential' needs b > 0, half the wheel base (here or in "
             "robot_defaults)");
  if (a.kinematics != Kinematics::Step && a.v_max * dt > limits::kMaxStepLength) {
    const Val* v = m.find("v_max");
    const std::string problem = "v_max " + fmt(a.v_max) + " x dt " + fmt(dt) + " = " +
                                fmt(a.v_max * dt) + " per tick, over " +
                                fmt(limits::kMaxStepLength) +
                                " (engine limit kMaxStepLength, Box2D's b2_maxTranslation)";
    if (v) ctx.fail(*v, problem);
    ctx.fail(m.self().loc, key_path_join(m.self().path, "v_max"), problem);
  }
}

// Where an agent was written, for the checks that come after reading.
struct AgentSource {
  Val map;
  Val id;
  Val pose;
  std::optional<Val> kinematics;
  std::string name;  // "robot 3" or "the evader"
};

AgentSpec read_robot(const Ctx& ctx, const Val& v, const AgentSpec& defaults, double dt,
                     AgentSource& src) {
  const MapReader m(ctx, v, with({"id", "pose", "fail_at"}, kPhysicalKeys));
  AgentSpec a = defaults;
  a.role = Role::Robot;
  src.id = m.require("id");
  const double id = read_number(ctx, src.id);
  if (id != std::floor(id) || id < 1)
    ctx.fail(src.id, "robot ids must be positive integers, got " + src.id.node.Scalar());
  a.id = read_int(ctx, src.id, 1, INT_MAX);
  src.pose = m.require("pose");
  a.pose = read_pose(ctx, src.pose);
  read_physical(ctx, m, a);
  if (const Val* f = m.find("fail_at")) a.fail_at = read_int(ctx, *f, 1, INT_MAX);
  check_kinematics_needs(ctx, m, a, dt);
  src.map = v;
  if (const Val* k = m.find("kinematics")) src.kinematics = *k;
  src.name = "robot " + std::to_string(a.id);
  return a;
}

// ---------------------------------------------------------------------------------------
// Obstacles

Obstacle read_box(const Ctx& ctx, const Val& v) {
  const MapReader m(ctx, v, {"center", "size", "angle_deg"});
  Obstacle o;
  o.kind = Obstacle::Kind::Box;
  o.center = read_vec2(ctx, m.require("center"));
  const Val& size = m.require("size");
  read_numbers(ctx, size, 2, "[width, height]");
  o.size = {read_size(ctx, ctx.element(size, 0, size.node[0])),
            read_size(ctx, ctx.element(size, 1, size.node[1]))};
  if (const Val* a = m.find("angle_deg")) o.angle = read_angle_deg(ctx, *a);
  o.points = box_corners(o.center, o.size, o.angle);
  return o;
}

Obstacle read_circle(const Ctx& ctx, const Val& v) {
  const MapReader m(ctx, v, {"center", "radius"});
  Obstacle o;
  o.kind = Obstacle::Kind::Circle;
  o.center = read_vec2(ctx, m.require("center"));
  o.radius = read_size(ctx, m.require("radius"));
  return o;
}

Obstacle read_polygon(const Ctx& ctx, const Val& v) {
  const MapReader m(ctx, v, {"points"});
  const Val& pv = m.require("points");
  const std::vector<Val> items = read_list(ctx, pv, "[x, y] points");
  if (items.size() < 3 || items.size() > 8)
    ctx.fail(pv, "a polygon needs 3 to 8 points (Box2D's limit is 8), got " +
                     std::to_string(items.size()));
  std::vector<Vec2> pts;
  for (const auto& item : items) pts.push_back(read_vec2(ctx, item));
  PolygonDefect d = find_polygon_defect(pts);
  // Then as Box2D will see it: float32 vertices, its slop-based tolerances.
  const bool as_float = d.kind == PolygonDefect::Kind::None;
  const std::vector<Vec2> as_box2d = rounded_to_float(pts);
  double diameter = 0.0;
  for (const auto& a : as_box2d)
    for (const auto& b : as_box2d) diameter = std::max(diameter, (a - b).norm());
  const double min_offset =
      std::max(limits::kPolygonMinOffset, limits::kPolygonRelativeOffset * diameter);
  if (as_float) d = find_polygon_defect(as_box2d, limits::kPolygonMinEdge, min_offset);
  const std::string in_float =
      as_float ? " once its vertices are rounded to float32 as Box2D gets them (engine limit " +
                     std::string(d.kind == PolygonDefect::Kind::Duplicate
                                     ? "kPolygonMinEdge " + fmt(limits::kPolygonMinEdge)
                                     : "kPolygonMinOffset: at least " + fmt(min_offset) + " off") +
                     ")"
               : "";
  const std::string at = "points[" + std::to_string(d.vertex) + "]";
  const std::string edge = "points[" + std::to_string(d.other) + "]-points[" +
                           std::to_string((d.other + 1) % pts.size()) + "]";
  switch (d.kind) {
    case PolygonDefect::Kind::Duplicate:
      ctx.fail(items[d.vertex], "duplicate point: closer than " + fmt(kPolygonWeldDistance) +
                                    " to points[" + std::to_string(d.other) + "]" + in_float);
    case PolygonDefect::Kind::Collinear:
      ctx.fail(pv, "degenerate polygon: " + at + " lies on the line of edge " + edge +
                       " (the polygon must be strictly convex)" + in_float);
    case PolygonDefect::Kind::NotConvex:
      ctx.fail(pv, "not a convex polygon: " + at + " lies outside edge " + edge + in_float);
    case PolygonDefect::Kind::None:
      break;
  }
  Obstacle o;
  o.kind = Obstacle::Kind::Polygon;
  o.points = counter_clockwise(pts);
  return o;
}

Obstacle read_obstacle(const Ctx& ctx, const Val& v) {
  const MapReader m(ctx, v, {"box", "circle", "polygon"});
  if (m.entries().empty()) ctx.fail(v, "an obstacle is a map with one key: box, circle or polygon");
  if (m.entries().size() > 1) {
    const auto& e = m.entries()[1];
    ctx.fail(e.key_loc, e.val.path,
             "an obstacle has exactly one shape, got both '" + m.entries()[0].key + "' and '" +
                 e.key + "' (write two list items)");
  }
  const auto& e = m.entries()[0];
  if (e.key == "box") return read_box(ctx, e.val);
  if (e.key == "circle") return read_circle(ctx, e.val);
  return read_polygon(ctx, e.val);
}

const char* obstacle_kind(const Obstacle& o) {
  switch (o.kind) {
    case Obstacle::Kind::Box:
      return "box";
    case Obstacle::Kind::Circle:
      return "circle";
    case Obstacle::Kind::Polygon:
      return "polygon";
  }
  return "?";
}

bool disc_overlaps_obstacle(const Vec2& c, double r, const Obstacle& o) {
  if (o.kind == Obstacle::Kind::Circle) return (c - o.center).norm() < r + o.radius;
  return disc_overlaps_convex(c, r, o.points);
}

std::string bounds_text(const Bounds& b) {
  return "[" + fmt(b.xmin) + ", " + fmt(b.ymin) + ", " + fmt(b.xmax) + ", " + fmt(b.ymax) + "]";
}

Bounds read_bounds(const Ctx& ctx, const Val& v) {
  read_numbers(ctx, v, 4, "[xmin, ymin, xmax, ymax]");
  double xs[4];
  for (size_t i = 0; i < 4; ++i) xs[i] = read_coordinate(ctx, ctx.element(v, i, v.node[i]));
  const Bounds b{xs[0], xs[1], xs[2], xs[3]};
  if (!(b.xmin < b.xmax)) ctx.fail(v, "xmin must be < xmax, got " + bounds_text(b));
  if (!(b.ymin < b.ymax)) ctx.fail(v, "ymin must be < ymax, got " + bounds_text(b));
  return b;
}

// ---------------------------------------------------------------------------------------
// Whole-world checks

// Where the agents and obstacles are, for the placement checks: a uniform grid (the engine's
// broad phase, physics/uniform_grid.h), so that a world of many robots is checked in about
// linear time rather than pair by pair. Each check reports what the pairwise loop would: the
// lowest-numbered obstacle or agent that fails it.
class PlacementIndex {
 public:
  PlacementIndex(const WorldSpec& w, const std::vector<AgentSpec>& agents) {
    std::vector<physics::Box> boxes;
    double cell = 0.0;
    for (const Obstacle& o : w.obstacles) {
      physics::Box b;
      if (o.kind == Obstacle::Kind::Circle) {
        b = {o.center.x() - o.radius, o.center.y() - o.radius, o.center.x() + o.radius,
             o.center.y() + o.radius};
      } else {
        b = {o.points[0].x(), o.points[0].y(), o.points[0].x(), o.points[0].y()};
        for (const Vec2& p : o.points)
          b = {std::min(b.x0, p.x()), std::min(b.y0, p.y()), std::max(b.x1, p.x()),
               std::max(b.y1, p.y())};
      }
      boxes.push_back(b);
    }
    std::vector<Vec2> centres;
    std::vector<double> radii;
    for (const AgentSpec& a : agents) {
      centres.push_back(a.pose.p);
      radii.push_back(a.radius);
      cell = std::max(cell, 4.0 * a.radius);
    }
    grid_.build_static(boxes, cell);
    grid_.build_agents(centres, radii);
  }
  // The first obstacle the disc overlaps, and the first agent below `below` it overlaps
  // (−1: none).
  int first_obstacle(const WorldSpec& w, const Vec2& c, double r) const {
    near(c, r);
    int first = -1;
    for (int k : statics_)
      if ((first < 0 || k < first) &&
          disc_overlaps_obstacle(c, r, w.obstacles[static_cast<size_t>(k)]))
        first = k;
    return first;
  }
  int first_agent(const std::vector<AgentSpec>& agents, const Vec2& c, double r, int below) const {
    near(c, r);
    int first = -1;
    for (int j : agents_) {
      if (j >= below || (first >= 0 && j > first)) continue;
      const AgentSpec& b = agents[static_cast<size_t>(j)];
      if ((c - b.pose.p).norm() < r + b.radius) first = j;
    }
    return first;
  }

 private:
  void near(const Vec2& c, double r) const {
    agents_.clear();
    statics_.clear();
    grid_.query(physics::UniformGrid::square(c, r), -1, agents_, statics_);
  }
  physics::UniformGrid grid_;
  mutable std::vector<int> agents_, statics_;
};

// Every agent's disc inside the bounds, clear of obstacles and of the other agents.
void check_placement(const Ctx& ctx, const WorldSpec& w, const std::vector<AgentSpec>& agents,
                     const std::vector<AgentSource>& srcs, const PlacementIndex& index) {
  for (size_t i = 0; i < agents.size(); ++i) {
    const AgentSpec& a = agents[i];
    const Val& at = srcs[i].pose;
    if (w.bounds && !w.bounds->contains(a.pose.p, a.radius))
      ctx.fail(at, srcs[i].name + " is outside the bounds " + bounds_text(*w.bounds) +
                       " (its disc of radius " + fmt(a.radius) + " must lie inside)");
    const int k = index.first_obstacle(w, a.pose.p, a.radius);
    if (k >= 0)
      ctx.fail(at, srcs[i].name + " overlaps obstacles[" + std::to_string(k) + "] (" +
                       obstacle_kind(w.obstacles[static_cast<size_t>(k)]) + ")");
    const int j = index.first_agent(agents, a.pose.p, a.radius, static_cast<int>(i));
    if (j >= 0) {
      const double d = (a.pose.p - agents[static_cast<size_t>(j)].pose.p).norm();
      ctx.fail(at, srcs[i].name + " overlaps " + srcs[static_cast<size_t>(j)].name + ": centres " +
                       fmt(d) + " apart, radii sum to " +
                       fmt(a.radius + agents[static_cast<size_t>(j)].radius));
    }
  }
}

void check_team_fits(const Ctx& ctx, const StrategyRead& team, const Val& robots_val,
                     const std::vector<AgentSpec>& robots, const std::vector<AgentSource>& srcs) {
  const StrategyInfo& info = *team.info;
  const int n = static_cast<int>(robots.size());
  const std::string who = "team strategy '" + info.name + "'";
  if (n < info.min_robots)
    ctx.fail(robots_val, who + " needs at least " + std::to_string(info.min_robots) +
                             " robots, got " + std::to_string(n));
  if (n > info.max_robots)
    ctx.fail(robots_val, who + " drives at most " + std::to_string(info.max_robots) + " robot" +
                             (info.max_robots == 1 ? "" : "s") + ", got " + std::to_string(n));
  std::vector<std::string> allowed;
  for (Kinematics k : info.kinematics) allowed.push_back(to_string(k));
  for (size_t i = 0; i < robots.size(); ++i) {
    const Kinematics k = robots[i].kinematics;
    if (std::find(info.kinematics.begin(), info.kinematics.end(), k) != info.kinematics.end())
      continue;
    const std::string problem = "kinematics '" + std::string(to_string(k)) +
                                "' is not supported by " + who + " (it drives: " + join(allowed) +
                                ")";
    if (srcs[i].kinematics) ctx.fail(*srcs[i].kinematics, problem);
    ctx.fail(srcs[i].map.loc, key_path_join(srcs[i].map.path, "kinematics"), problem);
  }
}

// A team that holds its distance to the evader in a band [L_goal - epsilon, L_goal + epsilon]
// (ddr-bounded) must sense the evader anywhere in that band, or it loses sight of it there.
void check_goal_in_range(const Ctx& ctx, const StrategyRead& team, const WorldSpec& w,
                         const std::vector<AgentSource>& srcs) {
  const auto goal = team.spec.params.find("L_goal");
  const auto eps = team.spec.params.find("epsilon");
  if (goal == team.spec.params.end() || eps == team.spec.params.end()) return;
  const double outer = goal->second + eps->second;
  for (size_t i = 0; i < w.robots.size(); ++i) {
    const AgentSpec& a = w.robots[i];
    if (!(outer > a.sensing_range)) continue;
    const std::string problem =
        "the goal band's outer edge L_goal + epsilon = " + fmt(goal->second) + " + " +
        fmt(eps->second) + " = " + fmt(outer) + " is beyond " + srcs[i].name + "'s sensing_range " +
        fmt(a.sensing_range) +
        ": it could not see the evader there (raise sensing_range or lower L_goal)";
    const auto at = team.param_vals.find("L_goal");
    if (at != team.param_vals.end()) ctx.fail(at->second, problem);
    const auto at_eps = team.param_vals.find("epsilon");
    if (at_eps != team.param_vals.end()) ctx.fail(at_eps->second, problem);
    ctx.fail(srcs[i].map.loc, key_path_join(srcs[i].map.path, "sensing_range"), problem);
  }
}

Event read_event(const Ctx& ctx, const Val& v, const WorldSpec& w, const PlacementIndex& index,
                 const std::vector<AgentSpec>& agents,
                 const std::unordered_map<int, size_t>& robot_ids) {
  const MapReader m(ctx, v, {"at", "teleport_evader", "fail"});
  Event e;
  e.at = read_int(ctx, m.require("at"), 1, INT_MAX);
  int actions = 0;
  for (const auto& entry : m.entries()) {
    if (entry.key == "at") continue;
    if (++actions > 1)
      ctx.fail(entry.key_loc, entry.val.path,
               "an event has exactly one action, got both teleport_evader and fail "
               "(write two events)");
  }
  if (actions == 0)
    ctx.fail(v, "an event needs one action: teleport_evader: [x, y] or fail: ROBOT_ID");
  const Val* tp = m.find("teleport_evader");
  const Val* fl = m.find("fail");
  if (tp) {
    e.kind = Event::Kind::TeleportEvader;
    e.position = read_vec2(ctx, *tp);
    const double r = w.evader.radius;
    if (w.bounds && !w.bounds->contains(e.position, r))
      ctx.fail(*tp, "teleport target is outside the bounds " + bounds_text(*w.bounds) +
                        " (the evader's disc of radius " + fmt(r) + " must lie inside)");
    const int k = index.first_obstacle(w, e.position, r);
    if (k >= 0)
      ctx.fail(*tp, "teleport target overlaps obstacles[" + std::to_string(k) + "] (" +
                        obstacle_kind(w.obstacles[static_cast<size_t>(k)]) + ")");
    // Robots are known only where they start; a target on a start is onto a robot.
    const int j = index.first_agent(agents, e.position, r, static_cast<int>(w.robots.size()));
    if (j >= 0) {
      const AgentSpec& robot = w.robots[static_cast<size_t>(j)];
      const double d = (e.position - robot.pose.p).norm();
      ctx.fail(*tp, "teleport target overlaps robot " + std::to_string(robot.id) +
                        " (at its initial pose): centres " + fmt(d) + " apart, radii sum to " +
                        fmt(r + robot.radius));
    }
  } else {
    e.kind = Event::Kind::Fail;
    e.robot = read_int(ctx, *fl, INT_MIN, INT_MAX);
    if (!robot_ids.count(e.robot)) ctx.fail(*fl, "no robot has id " + fl->node.Scalar());
  }
  return e;
}

WorldSpec convert(const Ctx& ctx, const Val& root) {
  const MapReader top(
      ctx, root,
      {"name", "description", "narrative", "plugins", "seed", "max_steps", "dt", "sensor", "bounds",
       "obstacles", "robot_defaults", "robots", "evader", "team", "events", "randomize"});
  WorldSpec w;
  const Val& name = top.require("name");
  w.name = read_string(ctx, name);
  if (const std::string problem = name_problem(w.name); !problem.empty()) ctx.fail(name, problem);
  if (const Val* v = top.find("description")) w.description = read_string(ctx, *v);
  // The name is the apps' to check (core knows no narratives); here only its form.
  if (const Val* v = top.find("narrative")) {
    w.narrative = read_string(ctx, *v);
    if (w.narrative.empty())
      ctx.fail(*v, "must not be empty (a narrative's name; leave the key out for none)");
    w.narrative_at = {ctx.file_of(v->loc), v->loc.line, v->loc.col};
  }
  if (const Val* v = top.find_section("plugins")) w.plugins = read_plugins(ctx, *v);
  if (const Val* v = top.find("seed")) w.seed = read_seed(ctx, *v);
  if (const Val* v = top.find("max_steps")) {
    w.max_steps = read_int(ctx, *v, 1, INT_MAX);
    if (w.max_steps > limits::kMaxSteps)
      ctx.fail(*v, "must be at most " + std::to_string(limits::kMaxSteps) +
                       " (engine limit kMaxSteps), got " + v->node.Scalar());
  }
  if (const Val* v = top.find("dt")) {
    read_positive(ctx, *v);
    w.dt = read_limited(ctx, *v, limits::kMinDt, limits::kMaxDt, "kMinDt..kMaxDt");
  }
  if (const Val* v = top.find_section("sensor")) {
    const MapReader m(ctx, *v, {"model", "rays"});
    if (const Val* mv = m.find("model")) w.sensor_model = read_sensor_model(ctx, *mv);
    if (const Val* r = m.find("rays")) {
      // Rays only mean something for the sampled model; never ignore them silently.
      if (w.sensor_model != SensorModel::Rays)
        ctx.fail(*r, "rays applies to 'model: rays' only (the sensor model here is exact)");
      w.rays_per_sector = read_int(ctx, *r, 1, limits::kMaxRays);
    }
  }
  if (const Val* v = top.find_section("bounds")) w.bounds = read_bounds(ctx, *v);
  if (const Val* v = top.find_section("obstacles")) {
    if (ctx.same_obstacles)
      w.obstacles = *ctx.same_obstacles;
    else
      for (const Val& item :
           read_list_at_most(ctx, *v, "obstacles", limits::kMaxObstacles, "kMaxObstacles"))
        w.obstacles.push_back(read_obstacle(ctx, item));
  }

  AgentSpec defaults;
  if (const Val* v = top.find_section("robot_defaults")) {
    const MapReader m(ctx, *v, kPhysicalKeys);
    read_physical(ctx, m, defaults);
  }

  const Val& robots_val = top.require("robots");
  const std::vector<Val> robot_vals =
      read_list_at_most(ctx, robots_val, "robots", limits::kMaxRobots, "kMaxRobots");
  if (robot_vals.empty()) ctx.fail(robots_val, "the team needs at least one robot");
  std::vector<AgentSource> srcs(robot_vals.size());
  std::unordered_map<int, size_t> robot_ids;  // id → its robots[] index
  for (size_t i = 0; i < robot_vals.size(); ++i) {
    w.robots.push_back(read_robot(ctx, robot_vals[i], defaults, w.dt, srcs[i]));
    const auto [it, fresh] = robot_ids.emplace(w.robots[i].id, i);
    if (!fresh)
      ctx.fail(srcs[i].id, "duplicate robot id " + std::to_string(w.robots[i].id) +
                               " (also robots[" + std::to_string(it->second) + "])");
  }

  const MapReader ev(ctx, top.require("evader"),
                     with({"pose", "strategy", "params"}, kPhysicalKeys));
  AgentSource evader_src;
  w.evader = defaults;
  w.evader.id = 0;
  w.evader.role = Role::Evader;
  evader_src.map = ev.self();
  evader_src.pose = ev.require("pose");
  evader_src.name = "the evader";
  w.evader.pose = read_pose(ctx, evader_src.pose);
  read_physical(ctx, ev, w.evader);
  check_kinematics_needs(ctx, ev, w.evader, w.dt);
  if (const Val* k = ev.find("kinematics")) evader_src.kinematics = *k;
  const StrategyRead evader_strategy = read_strategy(ctx, ev, StrategyInfo::Kind::Evader);
  w.evader_strategy = evader_strategy.spec;

  const MapReader team(ctx, top.require("team"), {"strategy", "params"});
  const StrategyRead team_strategy = read_strategy(ctx, team, StrategyInfo::Kind::Team);
  w.team = team_strategy.spec;
  check_team_fits(ctx, team_strategy, robots_val, w.robots, srcs);
  const auto& ek = evader_strategy.info->kinematics;
  if (std::find(ek.begin(), ek.end(), w.evader.kinematics) == ek.end()) {
    std::vector<std::string> allowed;
    for (Kinematics k : ek) allowed.push_back(to_string(k));
    const std::string problem = "kinematics '" + std::string(to_string(w.evader.kinematics)) +
                                "' is not supported by evader strategy '" +
                                evader_strategy.spec.name + "' (it drives: " + join(allowed) + ")";
    if (evader_src.kinematics) ctx.fail(*evader_src.kinematics, problem);
    ctx.fail(ev.self().loc, "evader.kinematics", problem);
  }

  check_goal_in_range(ctx, team_strategy, w, srcs);

  std::vector<AgentSpec> agents = w.robots;
  agents.push_back(w.evader);
  srcs.push_back(evader_src);
  const PlacementIndex index(w, agents);
  check_placement(ctx, w, agents, srcs, index);

  if (const Val* v = top.find_section("events")) {
    for (const Val& item : read_list_at_most(ctx, *v, "events", limits::kMaxEvents, "kMaxEvents"))
      w.events.push_back(read_event(ctx, item, w, index, agents, robot_ids));
  }
  std::stable_sort(w.events.begin(), w.events.end(),
                   [](const Event& a, const Event& b) { return a.at < b.at; });
  return w;
}

// ---------------------------------------------------------------------------------------
// Drawing (randomize)

bool tree_has_key(const YAML::Node& map, const std::string& key) {
  for (auto it = map.begin(); it != map.end(); ++it)
    if (it->first.IsScalar() && it->first.Scalar() == key) return true;
  return false;
}

const char* tree_kind(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsMap()) return "a map";
  if (n.IsSequence()) return "a list";
  return "a single value";
}

// Writes ov.value at ov.path over `root` as patches, never changing the tree: a node that
// exists is replaced by a patch at its path; at the first missing map key (or an empty value
// to be filled) a node of our own starts, into which the rest is written like apply_override
// does. Created keys are recorded in ov.created, as apply_override records them.
void add_patch(const YAML::Node& root, std::vector<Patch>& patches, Override& ov) {
  const std::string origin = ov.origin();
  YAML::Node cur = root;
  std::string path;
  for (size_t i = 0; i < ov.steps.size(); ++i) {
    const PathStep& step = ov.steps[i];
    const bool last = i + 1 == ov.steps.size();
    const std::string next_path =
        step.is_index ? key_path_index(path, step.index) : key_path_join(path, step.key);
    for (auto& p : patches)
      if (p.path == next_path) {  // an earlier draw's node of our own: write into it
        if (last)
          p.node = ov.value;
        else
          apply_override_from(p.node, ov, i + 1, next_path);
        return;
      }
    const std::string here = path.empty() ? "the top level" : "'" + path + "'";
    const YAML::Node& c = cur;
    if (step.is_index) {
      if (!c.IsSequence())
        throw InputError(origin, 1, step.column, next_path,
                         here + " is " + tree_kind(c) + ", not a list");
      if (step.index >= c.size())
        throw InputError(origin, 1, step.column, next_path,
                         "index past the end: " + here + " has " + std::to_string(c.size()) +
                             " element" + (c.size() == 1 ? "" : "s"));
      if (last) {
        patches.push_back({next_path, path, "", false, ov.value});
        return;
      }
      const YAML::Node next = c[step.index];
      cur.reset(next);
      path = next_path;
      continue;
    }
    if (!c.IsMap())
      throw InputError(origin, 1, step.column, next_path,
                       here + " is " + tree_kind(c) + ", not a map");
    const bool has = tree_has_key(c, step.key);
    if (has) {
      const YAML::Node next = c[step.key];
      if (last) {
        patches.push_back({next_path, path, step.key, false, ov.value});
        return;
      }
      if (!next.IsNull()) {
        cur.reset(next);
        path = next_path;
        continue;
      }
    }
    patches.push_back(
        {next_path, path, step.key, !has, last ? ov.value : YAML::Node(YAML::NodeType::Map)});
    ov.created.emplace_back(next_path, step.column);
    if (!last) apply_override_from(patches.back().node, ov, i + 1, next_path);
    return;
  }
}

[[noreturn]] void entry_fail(const RandomizeEntry& e, const std::string& problem) {
  throw InputError(e.source, e.line, e.col, e.where(), problem);
}

// The patch at `path`, if any (the overrides and draws written over a tree, as Ctx sees them).
const Patch* patch_at(const std::vector<Patch>& patches, const std::string& path) {
  for (const auto& p : patches)
    if (p.path == path) return &p;
  return nullptr;
}

// The concrete keys of an entry's key path in the tree with its patches ([*] over every
// element).
void expand_key(const RandomizeEntry& e, const YAML::Node& cur, const std::vector<Patch>& patches,
                const std::vector<PathStep>& steps, size_t i, const std::string& path,
                std::vector<std::string>& out) {
  if (i == steps.size()) {
    out.push_back(path);
    return;
  }
  const PathStep& s = steps[i];
  if (s.any) {
    if (!cur.IsDefined() || !cur.IsSequence())
      entry_fail(e, "[*] needs a list, and '" + path + "' is " + tree_kind(cur));
    for (size_t k = 0; k < cur.size(); ++k) {
      const std::string next = key_path_index(path, k);
      const Patch* p = patch_at(patches, next);
      expand_key(e, p ? p->node : YAML::Node(cur[k]), patches, steps, i + 1, next, out);
    }
    return;
  }
  const std::string next = s.is_index ? key_path_index(path, s.index) : key_path_join(path, s.key);
  if (const Patch* p = patch_at(patches, next)) {
    expand_key(e, p->node, patches, steps, i + 1, next, out);
    return;
  }
  if (s.is_index ? cur.IsDefined() && cur.IsSequence() && s.index < cur.size()
                 : cur.IsDefined() && cur.IsMap() && tree_has_key(cur, s.key)) {
    expand_key(e, s.is_index ? cur[s.index] : cur[s.key], patches, steps, i + 1, next, out);
    return;
  }
  // Not in the tree: the draw writes it there (the loader then says whether the world has
  // such a key), but an index further on has no list to go into.
  std::string rest = next;
  for (size_t k = i + 1; k < steps.size(); ++k) {
    if (steps[k].is_index) {
      std::string problem = "unknown key path: the world has no '" + next + "'";
      if (!s.is_index && cur.IsDefined() && cur.IsMap()) {
        std::vector<std::string> names;
        for (auto it = cur.begin(); it != cur.end(); ++it)
          if (it->first.IsScalar()) names.push_back(it->first.Scalar());
        const std::string guess = did_you_mean(s.key, names);
        if (!guess.empty()) problem += ", did you mean '" + key_path_join(path, guess) + "'?";
      }
      entry_fail(e, problem);
    }
    rest = key_path_join(rest, steps[k].key);
  }
  out.push_back(rest);
}

// The node at a concrete key of the tree with its patches, or an undefined node when it
// does not have it.
YAML::Node tree_at(const YAML::Node& root, const std::vector<Patch>& patches,
                   const std::string& key) {
  YAML::Node cur = root;
  std::string path;
  for (const auto& s : parse_key_path(key, key, false)) {
    path = s.is_index ? key_path_index(path, s.index) : key_path_join(path, s.key);
    if (const Patch* p = patch_at(patches, path)) {
      cur.reset(p->node);
      continue;
    }
    const YAML::Node& c = cur;
    if (s.is_index ? !(c.IsSequence() && s.index < c.size())
                   : !(c.IsMap() && tree_has_key(c, s.key)))
      return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node next = s.is_index ? c[s.index] : c[s.key];
    cur.reset(next);
  }
  return cur;
}

double jitter_base(const RandomizeEntry& e, const YAML::Node& n, const std::string& key) {
  double x = 0.0;
  if (!n.IsScalar() || n.Tag() == "!" || parse_number(n.Scalar(), x) != NumberParse::Ok)
    entry_fail(e, "a jitter adds to numbers, and " + key + " is " + describe(n));
  return x;
}

bool plain_number(const std::string& text, double& x) {
  return parse_number(text, x) == NumberParse::Ok;
}

[[noreturn]] void rethrow_yaml(const YAML::Exception& e, const std::string& name) {
  // Conversion never asks yaml-cpp to convert types, but no yaml-cpp exception may
  // escape the loader whatever happens.
  const int line = e.mark.is_null() ? 1 : e.mark.line + 1;
  const int col = e.mark.is_null() ? 1 : e.mark.column + 1;
  throw InputError(name, line, col, "", "YAML error: " + e.msg);
}

}  // namespace

namespace {

// Whether key path `key` is `top` or lies inside it.
bool key_within(const std::string& key, const std::string& top) {
  return key.rfind(top, 0) == 0 &&
         (key.size() == top.size() || key[top.size()] == '.' || key[top.size()] == '[');
}

}  // namespace

// The parsed world file, shared by every template made from it and never changed: the
// overrides of each are patches over it (Ctx reads the tree through them), so a sweep's
// grid points parse the file once.
struct WorldSource::Tree {
  std::string name;                 // the source as errors name it
  YAML::Node doc;                   // without its randomize block
  std::vector<RandomizeEntry> own;  // the world's randomize block
  // The obstacles as read by a template whose overrides leave them alone: every such
  // template reads the same (Ctx::same_obstacles).
  std::optional<std::vector<Obstacle>> plain_obstacles;
  std::mutex mu;  // yaml-cpp promises nothing about concurrent reads of one tree
};

WorldSource WorldSource::from_text(const std::string& text, const std::string& source) {
  auto t = std::make_shared<Tree>();
  t->name = source.empty() ? "<text>" : source;
  try {
    t->doc = parse_yaml_text(text, t->name, "world file");
    if (t->doc.IsMap()) {
      // The world's randomize block is read before any override (its locations are the
      // file's) and taken out of the tree: it describes draws, not the world.
      for (auto it = t->doc.begin(); it != t->doc.end(); ++it)
        if (it->first.IsScalar() && it->first.Scalar() == "randomize") {
          const YAML::Mark km = it->first.Mark();
          t->own = read_randomize_block(it->second, t->name, km.line + 1, km.column + 1);
        }
      if (tree_has_key(t->doc, "randomize")) t->doc.remove("randomize");
    }
  } catch (const YAML::Exception& e) {
    rethrow_yaml(e, t->name);
  }
  WorldSource w;
  w.tree_ = std::move(t);
  w.source_ = source;
  return w;
}

WorldSource WorldSource::read_file(const std::string& path) {
  return from_text(read_text_file(path, "world file"), path);
}

struct WorldTemplate::Impl {
  std::shared_ptr<WorldSource::Tree> tree;
  const StrategyCatalog* catalog = nullptr;
  std::vector<Override> overrides;
  std::vector<Patch> patches;                     // the overrides written over tree->doc
  std::map<std::string, std::string> file_names;  // Ctx::file_names()
  WorldSpec base;
  std::vector<RandomizeEntry> entries;
  // What the entries draw in this tree (fixed by the tree, not the seed): per concrete key,
  // and for a jitter per component with a half-width > 0.
  struct Component {
    std::string key;
    double base = 0.0, half_width = 0.0;
  };
  struct Target {
    size_t entry = 0;
    std::string key;
    std::vector<Component> jitter;
  };
  std::vector<Target> targets;
};

WorldTemplate WorldTemplate::from_source(const WorldSource& src,
                                         const std::vector<std::string>& overrides,
                                         const StrategyCatalog& catalog,
                                         const std::vector<RandomizeEntry>& extra) {
  auto m = std::make_shared<Impl>();
  m->tree = src.tree_;
  m->catalog = &catalog;
  const std::string& name = m->tree->name;
  const YAML::Node& doc = m->tree->doc;
  std::lock_guard<std::mutex> lock(m->tree->mu);
  try {
    Ctx ctx(name, catalog);
    const Val root = ctx.root(doc);
    // Before the overrides, which would otherwise be blamed for a bad file.
    if (!doc.IsMap())
      ctx.fail(root,
               "the top level must be a map of world keys (name, robots, evader, team, "
               "...), got " +
                   describe(doc));
    const std::vector<RandomizeEntry>& own = m->tree->own;
    for (const char* who : {"team", "evader"})
      if (tree_has_key(doc, who) && doc[who].IsMap() && tree_has_key(doc[who], "strategy") &&
          doc[who]["strategy"].IsScalar())
        ctx.file_names()[std::string(who) + ".strategy"] = doc[who]["strategy"].Scalar();
    for (const auto& text_override : overrides) {
      Override ov = parse_override(text_override);
      if (!ov.steps.front().is_index && ov.steps.front().key == "randomize")
        throw InputError(ov.origin(), 1, 1, ov.path,
                         "randomize entries cannot be set with --set (write them in the world "
                         "file or in a sweep file's randomize)");
      add_patch(doc, ctx.patches(), ov);
      ctx.overrides().push_back(std::move(ov));
    }
    bool obstacles_set = false;
    for (const auto& ov : ctx.overrides())
      obstacles_set = obstacles_set || key_within(ov.path, "obstacles");
    if (!obstacles_set && m->tree->plain_obstacles) ctx.same_obstacles = &*m->tree->plain_obstacles;
    m->base = convert(ctx, root);
    if (!obstacles_set && !m->tree->plain_obstacles) m->tree->plain_obstacles = m->base.obstacles;
    m->base.source = src.source_;
    m->base.randomize = own;
    m->overrides = ctx.overrides();
    m->patches = ctx.patches();
    m->file_names = ctx.file_names();

    // A sweep's entry replaces the world's entry with the same key; any other overlap
    // would draw one value twice.
    for (const auto& o : own) {
      bool replaced = false;
      for (const auto& x : extra) replaced = replaced || x.key == o.key;
      if (!replaced) m->entries.push_back(o);
    }
    const size_t n_own = m->entries.size();
    for (const auto& x : extra) {
      for (size_t i = 0; i < n_own; ++i) {
        const RandomizeEntry& o = m->entries[i];
        if (key_relation(x.key, o.key) != KeyRelation::Disjoint)
          entry_fail(x, "overlaps the world's randomize entry '" + o.key + "' (" + o.location() +
                            "): each value is drawn by one entry only (an entry with the same "
                            "key replaces the world's)");
      }
      m->entries.push_back(x);
    }
    // An override under a drawn key would be silently replaced by the draw.
    for (const auto& ov : m->overrides)
      for (const auto& e : m->entries) {
        if (e.dist == Distribution::Jitter) continue;  // a jitter adds to the overridden value
        const KeyRelation rel = key_relation(e.key, ov.path);
        if (rel == KeyRelation::Same || rel == KeyRelation::SecondInside)
          throw InputError(ov.origin(), 1, ov.key_column(), ov.path,
                           "is drawn by randomize entry '" + e.key + "' (" + e.location() +
                               "), which would replace this value");
      }
    for (size_t i = 0; i < m->entries.size(); ++i) {
      const RandomizeEntry& e = m->entries[i];
      std::vector<std::string> keys;
      expand_key(e, doc, m->patches, parse_key_path(e.key, e.key, true), 0, "", keys);
      for (const auto& key : keys) {
        Impl::Target t{i, key, {}};
        if (e.dist == Distribution::Jitter) {
          const YAML::Node n = tree_at(doc, m->patches, key);
          if (!n.IsDefined() || n.IsNull())
            entry_fail(e,
                       "a jitter adds to the value at " + key + ", which the world does not set");
          const size_t arity = n.IsSequence() ? n.size() : 1;
          if (n.IsSequence() && e.jitter_scalar)
            entry_fail(e, key + " has " + std::to_string(arity) +
                              " values: give one half-width per value, e.g. {jitter: [a1, ..., a" +
                              std::to_string(arity) + "]}");
          if (e.args.size() != arity)
            entry_fail(e, "jitter has " + std::to_string(e.args.size()) + " half-width" +
                              (e.args.size() == 1 ? "" : "s") + " but " + key + " has " +
                              std::to_string(arity) + " value" + (arity == 1 ? "" : "s"));
          for (size_t c = 0; c < arity; ++c) {
            if (e.args[c] == 0.0) continue;  // nothing drawn, nothing recorded
            const std::string ck = n.IsSequence() ? key_path_index(key, c) : key;
            const YAML::Node v = n.IsSequence() ? YAML::Node(n[c]) : n;
            t.jitter.push_back({ck, jitter_base(e, v, ck), e.args[c]});
          }
        }
        m->targets.push_back(std::move(t));
      }
    }
  } catch (const YAML::Exception& e) {
    rethrow_yaml(e, name);
  }
  WorldTemplate t;
  t.impl_ = std::move(m);
  return t;
}

WorldTemplate WorldTemplate::from_text(const std::string& text, const std::string& source,
                                       const std::vector<std::string>& overrides,
                                       const StrategyCatalog& catalog,
                                       const std::vector<RandomizeEntry>& extra) {
  return from_source(WorldSource::from_text(text, source), overrides, catalog, extra);
}

WorldTemplate WorldTemplate::from_file(const std::string& path,
                                       const std::vector<std::string>& overrides,
                                       const StrategyCatalog& catalog,
                                       const std::vector<RandomizeEntry>& extra) {
  return from_source(WorldSource::read_file(path), overrides, catalog, extra);
}

const WorldSpec& WorldTemplate::base() const { return impl_->base; }
const std::vector<RandomizeEntry>& WorldTemplate::entries() const { return impl_->entries; }

WorldSpec WorldTemplate::draw(uint64_t seed) const {
  Impl& m = *impl_;
  // The values first (pure functions of the seed and the keys), then the world they make.
  std::vector<DrawnValue> values;
  std::vector<std::string> sets;  // KEY=VALUE per value
  std::vector<size_t> entry_of;   // the entry of each value (non-decreasing)
  for (const auto& t : m.targets) {
    const RandomizeEntry& e = m.entries[t.entry];
    auto put = [&](DrawnValue v) {
      sets.push_back(v.key + "=" + v.text);
      entry_of.push_back(t.entry);
      values.push_back(std::move(v));
    };
    if (e.dist == Distribution::Jitter) {
      for (const auto& c : t.jitter) {
        const double x = randomize_number(e, seed, c.key, c.base, c.half_width);
        put({c.key, true, x, randomize_number_text(x)});
      }
    } else if (e.dist == Distribution::Choice) {
      DrawnValue v{t.key, false, 0.0, e.choices[randomize_choice(e, seed, t.key)]};
      v.numeric = plain_number(v.text, v.value);
      put(std::move(v));
    } else {
      const double x = randomize_number(e, seed, t.key);
      put({t.key, true, x, randomize_number_text(x)});
    }
  }
  // Whether a drawn value lies in the obstacles (a key `obstacles`, `obstacles[…]…`).
  bool obstacles_drawn = false;
  for (const auto& v : values) obstacles_drawn = obstacles_drawn || key_within(v.key, "obstacles");
  // A drawn value at or inside an override's patch is written into that patch's node
  // (add_patch): then the overrides are read again for each attempt, so that the template's
  // own nodes never change. Otherwise the draw's patches sit beside the template's.
  bool into_override = false;
  for (const auto& v : values)
    for (const auto& p : m.patches) into_override = into_override || key_within(v.key, p.path);
  const std::string& name = m.tree->name;
  const YAML::Node& doc = m.tree->doc;
  std::lock_guard<std::mutex> lock(m.tree->mu);
  auto attempt = [&](size_t count) {
    Ctx ctx(name, *m.catalog);
    if (!into_override) {
      ctx.overrides() = m.overrides;
      ctx.patches() = m.patches;
    } else {
      for (const auto& o : m.overrides) {
        Override ov = parse_override(o.text);
        add_patch(doc, ctx.patches(), ov);
        ctx.overrides().push_back(std::move(ov));
      }
    }
    if (!obstacles_drawn) ctx.same_obstacles = &m.base.obstacles;
    ctx.file_names() = m.file_names;
    for (size_t i = 0; i < count; ++i) {
      Override ov = parse_override(sets[i]);
      add_patch(doc, ctx.patches(), ov);
      ctx.overrides().push_back(std::move(ov));
    }
    return convert(ctx, ctx.root(doc));
  };
  try {
    try {
      WorldSpec w = attempt(sets.size());
      w.source = m.base.source;
      w.seed = seed;
      w.drawn = std::move(values);
      return w;
    } catch (const InputError& err) {
      // The entry to blame: the one whose value the error names, else the first whose
      // values, added entry by entry, make the world fail (a robot jittered into an obstacle
      // is reported at the robot's pose in the world file).
      size_t blamed = m.entries.size();
      for (size_t i = 0; i < sets.size() && blamed == m.entries.size(); ++i)
        if (err.file() == "--set " + sets[i]) blamed = entry_of[i];
      for (size_t k = 0, count = 0; k < m.entries.size() && blamed == m.entries.size(); ++k) {
        while (count < sets.size() && entry_of[count] == k) ++count;
        try {
          (void)attempt(count);
        } catch (const InputError&) {
          blamed = k;
        }
      }
      if (blamed == m.entries.size()) throw;
      entry_fail(m.entries[blamed],
                 "with seed " + std::to_string(seed) + " the drawn world is invalid: " +
                     (err.key().empty() ? "" : err.key() + ": ") + err.problem());
    }
  } catch (const YAML::Exception& e) {
    rethrow_yaml(e, name);
  }
}

WorldSpec load_world_text(const std::string& text, const std::string& source,
                          const std::vector<std::string>& overrides,
                          const StrategyCatalog& catalog) {
  return WorldTemplate::from_text(text, source, overrides, catalog).base();
}

WorldSpec load_world_file(const std::string& path, const std::vector<std::string>& overrides,
                          const StrategyCatalog& catalog) {
  return load_world_text(read_text_file(path, "world file"), path, overrides, catalog);
}

}  // namespace hunt
