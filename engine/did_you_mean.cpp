#include "engine/did_you_mean.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <vector>

namespace hunt {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Optimal-string-alignment distance: Levenshtein plus adjacent transpositions, the
// commonest typo ("raduis").
size_t edit_distance(const std::string& a, const std::string& b) {
  const size_t n = a.size(), m = b.size();
  std::vector<std::vector<size_t>> d(n + 1, std::vector<size_t>(m + 1));
  for (size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (size_t i = 1; i <= n; ++i)
    for (size_t j = 1; j <= m; ++j) {
      const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

}  // namespace

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  if (word.empty()) return "";
  const std::string w = lower(word);
  std::string best;
  size_t best_d = SIZE_MAX;
  for (const auto& c : candidates) {
    const size_t d = edit_distance(w, lower(c));
    if (d < best_d) best_d = d, best = c;
  }
  if (best_d <= std::max<size_t>(1, w.size() / 3)) return best;
  // A truncated or extended name ("tau" for "tau_deg") is far in edits but obvious.
  for (const auto& c : candidates) {
    const std::string lc = lower(c);
    if ((w.size() >= 3 && lc.starts_with(w)) || (lc.size() >= 3 && w.starts_with(lc))) return c;
  }
  return "";
}

std::string unknown_problem(const std::string& name, const std::vector<std::string>& allowed,
                            const std::string& noun, const std::string& owner) {
  std::string s = "unknown " + noun + " '" + name + "'" + owner;
  const std::string guess = did_you_mean(name, allowed);
  if (!guess.empty()) return s + ", did you mean '" + guess + "'?";
  if (allowed.empty()) return s + " (there are none)";
  return s + " (expected one of: " + join_names(allowed) + ")";
}

std::string join_names(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& w : names) s += (s.empty() ? "" : ", ") + w;
  return s;
}

}  // namespace hunt
