// Free conditions drawn per episode (docs/worlds.md "Randomize"): a world file's or a sweep
// file's `randomize:` block maps world key paths (`[*]` = every element of a list) to a
// distribution. Each concrete scalar is drawn from its own RNG stream keyed by the episode's
// seed and the concrete key alone, so every team strategy and grid point gets the same draws
// at one seed (paired comparisons), and the simulation's own streams are untouched.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hunt {

enum class Distribution { Uniform, Normal, Choice, Jitter };
const char* to_string(Distribution d);

struct RandomizeEntry {
  std::string key;  // a world key path as written; [*] matches every element
  Distribution dist = Distribution::Uniform;
  // uniform: lo, hi; normal: mean, sigma; jitter: one half-width per component
  std::vector<double> args;
  bool jitter_scalar = false;        // jitter written as one number, not a list
  std::vector<std::string> choices;  // choice: the options as YAML flow text
  std::string text;                  // the distribution as YAML flow text ({uniform: [0, 360]})
  std::string source;                // the file it is written in
  int line = 0, col = 0;             // where its key is written (1-based)

  // How errors name it: randomize.KEY.
  std::string where() const { return "randomize." + key; }
  std::string location() const;  // FILE:LINE:COL

  bool operator==(const RandomizeEntry&) const = default;
};

// One value drawn for an episode, as written into its world.
struct DrawnValue {
  std::string key;      // concrete (no [*]), e.g. evader.pose[2] or robots[0].pose[1]
  bool numeric = true;  // false for a choice of a non-number (then only `text` holds it)
  double value = 0.0;   // the number written into the world (a jitter: base + offset)
  std::string text;     // the value as YAML flow text

  bool operator==(const DrawnValue&) const = default;
};

// The RNG stream of one concrete key. Its top byte ('R') is used by no simulation stream
// (robot ids, kEvaderStream and kNoiseStreamBase + id all have other top bytes), so a draw
// never shares a stream with the episode it configures.
uint64_t randomize_stream(const std::string& concrete_key);
constexpr uint64_t kRandomizeStreamTag = 0x52ULL << 56;

// The uniform number in [0, 1) (or standard normal) behind the draw of `concrete_key`.
double randomize_unit(uint64_t seed, const std::string& concrete_key);
double randomize_normal(uint64_t seed, const std::string& concrete_key);

// The number a distribution gives for `concrete_key` at `seed`. Jitter: base plus a uniform
// offset in [-half_width, half_width). Not for Choice.
double randomize_number(const RandomizeEntry& e, uint64_t seed, const std::string& concrete_key,
                        double base = 0.0, double half_width = 0.0);
// The option a choice entry picks.
size_t randomize_choice(const RandomizeEntry& e, uint64_t seed, const std::string& concrete_key);

// How two key paths (with [*]) relate: the same node(s), one inside the other, or apart.
enum class KeyRelation { Disjoint, Same, FirstInside, SecondInside };
KeyRelation key_relation(const std::string& a, const std::string& b);

// Shortest text that reads back to exactly v (never "-0").
std::string randomize_number_text(double v);

}  // namespace hunt
