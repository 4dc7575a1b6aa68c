#include "io/randomize_reader.h"
#include "engine/did_you_mean.h"

#include <algorithm>
#include <cmath>

#include "hunt/errors.h"
#include "hunt/limits.h"
#include "io/located_value.h"
#include "io/scalar_reader.h"
#include "engine/number_format.h"
#include "io/yaml_overrides.h"

namespace hunt {

// ---------------------------------------------------------------------------------------
// Reading a block

namespace {

struct Where {
  int line = 1, col = 1;
};

Where where(const YAML::Node& n, Where fallback) {
  const YAML::Mark m = n.Mark();
  if (m.is_null() || m.line < 0) return fallback;
  return {m.line + 1, m.column + 1};
}

class BlockReader {
 public:
  explicit BlockReader(const std::string& source) : source_(source) {}
  [[noreturn]] void fail(Where w, const std::string& key, const std::string& problem) const {
    throw InputError(source_, w.line, w.col, key, problem);
  }
  // A finite number written as a plain, untagged YAML scalar (a quoted "2" is a string), read
  // as the world's numbers are (io/scalar_reader.h).
  double number(const YAML::Node& n, Where w, const std::string& key) const {
    if (!plain_untagged(n)) fail(w, key, "expected a number, got " + describe(n));
    double x = 0.0;
    switch (parse_number(n.Scalar(), x)) {
      case NumberParse::Ok:
        return x;
      case NumberParse::NonFinite:
        fail(w, key, "non-finite number '" + n.Scalar() + "' is not allowed");
      case NumberParse::OutOfRange:
        fail(w, key, "number '" + clip(n.Scalar()) + "' is out of range");
      case NumberParse::NotANumber:
        break;
    }
    fail(w, key, "expected a number, got '" + clip(n.Scalar()) + "'");
  }

 private:
  const std::string& source_;
};

const char* kDistributions =
    "{uniform: [lo, hi]}, {normal: [mean, sigma]}, {jitter: [a, ...]} or {choice: [v1, v2, ...]}";

}  // namespace

std::string randomize_flow_text(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

std::vector<RandomizeEntry> read_randomize_block(const YAML::Node& block, const std::string& source,
                                                 int line, int col) {
  const BlockReader r(source);
  const Where at{line, col};
  std::vector<RandomizeEntry> out;
  if (!block.IsDefined() || block.IsNull()) return out;
  if (!block.IsMap())
    r.fail(
        where(block, at), "randomize",
        "expected a map of key path -> distribution, e.g. {evader.pose[2]: {uniform: [0, 360]}}");
  for (const auto& kv : block) {
    const Where kw = where(kv.first, at);
    if (!kv.first.IsScalar()) r.fail(kw, "randomize", "keys must be world key paths");
    const std::string written = kv.first.Scalar();
    RandomizeEntry e;
    e.source = source;
    e.line = kw.line;
    e.col = kw.col;
    std::vector<PathStep> steps;
    try {
      steps = parse_key_path(written, written, true);
    } catch (const InputError& err) {
      r.fail({kw.line, kw.col + err.column() - 1}, "randomize." + written,
             err.problem() + " (a key path like evader.pose[2] or robots[*].pose)");
    }
    e.key = key_path_text(steps);
    const std::string key = e.where();
    if (steps.front().is_index) r.fail(kw, key, "a key path starts with a name");
    if (steps.front().key == "randomize") r.fail(kw, key, "randomize cannot draw its own entries");
    for (const auto& o : out) {
      const KeyRelation rel = key_relation(e.key, o.key);
      const std::string first = " (" + std::to_string(o.line) + ":" + std::to_string(o.col) + ")";
      if (rel == KeyRelation::Same)
        r.fail(kw, key,
               (o.key == e.key ? "duplicate key" : "the same values as '" + o.key + "'") + first);
      if (rel != KeyRelation::Disjoint)
        r.fail(kw, key,
               "overlaps the entry '" + o.key + "'" + first +
                   ": each value is drawn by one entry only");
    }
    const YAML::Node& d = kv.second;
    const Where dw = where(d, kw);
    if (!d.IsMap() || d.size() != 1)
      r.fail(dw, key,
             std::string("expected one distribution: ") + kDistributions + ", got " + describe(d));
    const auto dist_kv = *d.begin();
    const Where nw = where(dist_kv.first, dw);
    const std::string name = dist_kv.first.IsScalar() ? dist_kv.first.Scalar() : "";
    const std::vector<std::string> names{"uniform", "normal", "choice", "jitter"};
    if (name == "uniform")
      e.dist = Distribution::Uniform;
    else if (name == "normal")
      e.dist = Distribution::Normal;
    else if (name == "choice")
      e.dist = Distribution::Choice;
    else if (name == "jitter")
      e.dist = Distribution::Jitter;
    else {
      const std::string guess = did_you_mean(name, names);
      r.fail(nw, key,
             "unknown distribution '" + name + "'" +
                 (guess.empty() ? std::string(" (expected uniform, normal, choice or jitter)")
                                : ", did you mean '" + guess + "'?"));
    }
    const YAML::Node& args = dist_kv.second;
    const Where aw = where(args, nw);
    const std::string akey = key + "." + name;
    auto list_of = [&](size_t n, const char* shape) {
      if (!args.IsSequence() || args.size() != n)
        r.fail(aw, akey,
               std::string("expected ") + std::to_string(n) + " numbers " + shape + ", got " +
                   describe(args));
      for (size_t i = 0; i < n; ++i) e.args.push_back(r.number(args[i], where(args[i], aw), akey));
    };
    switch (e.dist) {
      case Distribution::Uniform:
        list_of(2, "[lo, hi]");
        if (e.args[0] > e.args[1])
          r.fail(aw, akey,
                 "lo must be <= hi, got [" + randomize_number_text(e.args[0]) + ", " +
                     randomize_number_text(e.args[1]) + "]");
        break;
      case Distribution::Normal:
        list_of(2, "[mean, sigma]");
        if (e.args[1] < 0)
          r.fail(where(args[1], aw), akey, "sigma must be >= 0, got " + args[1].Scalar());
        break;
      case Distribution::Jitter:
        if (args.IsScalar()) {
          e.jitter_scalar = true;
          e.args.push_back(r.number(args, aw, akey));
        } else if (args.IsSequence() && args.size() > 0) {
          for (size_t i = 0; i < args.size(); ++i)
            e.args.push_back(r.number(args[i], where(args[i], aw), akey));
        } else {
          r.fail(aw, akey,
                 "expected a half-width a or a list [a1, a2, ...], one per component, got " +
                     describe(args));
        }
        for (size_t i = 0; i < e.args.size(); ++i)
          if (e.args[i] < 0)
            r.fail(e.jitter_scalar ? aw : where(args[i], aw), akey,
                   "half-widths must be >= 0, got " + randomize_number_text(e.args[i]));
        break;
      case Distribution::Choice:
        if (!args.IsSequence() || args.size() == 0)
          r.fail(aw, akey,
                 "expected a non-empty list of values [v1, v2, ...], got " + describe(args));
        for (const auto& v : args) {
          if (!v.IsDefined() || v.IsNull()) r.fail(where(v, aw), akey, "a value is empty");
          e.choices.push_back(randomize_flow_text(v));
        }
        break;
    }
    // Drawing does arithmetic on the arguments (hi - lo, mean + sigma * z): keep it finite.
    for (const double a : e.args)
      if (std::abs(a) > limits::kMaxParamMagnitude)
        r.fail(aw, akey,
               "arguments must be at most " + randomize_number_text(limits::kMaxParamMagnitude) +
                   " in magnitude (engine limit kMaxParamMagnitude), got " +
                   randomize_number_text(a));
    e.text = randomize_flow_text(d);
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace hunt
