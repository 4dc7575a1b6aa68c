#include "hunt/randomize.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "engine/key_path.h"
#include "hunt/limits.h"
#include "engine/number_format.h"
#include "hunt/rng.h"

namespace hunt {

const char* to_string(Distribution d) {
  switch (d) {
    case Distribution::Uniform:
      return "uniform";
    case Distribution::Normal:
      return "normal";
    case Distribution::Choice:
      return "choice";
    case Distribution::Jitter:
      return "jitter";
  }
  return "?";
}

std::string RandomizeEntry::location() const {
  return source + ":" + std::to_string(line) + ":" + std::to_string(col);
}

uint64_t randomize_stream(const std::string& concrete_key) {
  // FNV-1a over the key's bytes, its top byte replaced by the tag.
  uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : concrete_key) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return kRandomizeStreamTag | (h & 0x00FFFFFFFFFFFFFFULL);
}

double randomize_unit(uint64_t seed, const std::string& concrete_key) {
  Rng r(seed, randomize_stream(concrete_key));
  return r.uniform01();
}

double randomize_normal(uint64_t seed, const std::string& concrete_key) {
  Rng r(seed, randomize_stream(concrete_key));
  return r.normal();
}

double randomize_number(const RandomizeEntry& e, uint64_t seed, const std::string& concrete_key,
                        double base, double half_width) {
  switch (e.dist) {
    case Distribution::Uniform:
      return e.args[0] + (e.args[1] - e.args[0]) * randomize_unit(seed, concrete_key);
    case Distribution::Normal:
      return e.args[0] + e.args[1] * randomize_normal(seed, concrete_key);
    case Distribution::Jitter:
      return base + half_width * (2.0 * randomize_unit(seed, concrete_key) - 1.0);
    case Distribution::Choice:
      break;
  }
  return 0.0;
}

size_t randomize_choice(const RandomizeEntry& e, uint64_t seed, const std::string& concrete_key) {
  const size_t n = e.choices.size();
  const auto k = static_cast<size_t>(randomize_unit(seed, concrete_key) * static_cast<double>(n));
  return std::min(k, n - 1);
}

KeyRelation key_relation(const std::string& a, const std::string& b) {
  const std::vector<PathStep> x = parse_key_path(a, a, true), y = parse_key_path(b, b, true);
  const size_t n = std::min(x.size(), y.size());
  for (size_t i = 0; i < n; ++i) {
    if (x[i].is_index != y[i].is_index) return KeyRelation::Disjoint;
    if (x[i].is_index) {
      if (!x[i].any && !y[i].any && x[i].index != y[i].index) return KeyRelation::Disjoint;
    } else if (x[i].key != y[i].key) {
      return KeyRelation::Disjoint;
    }
  }
  if (x.size() == y.size()) return KeyRelation::Same;
  return x.size() > y.size() ? KeyRelation::FirstInside : KeyRelation::SecondInside;
}

std::string randomize_number_text(double v) { return fmt_double(v); }

}  // namespace hunt
