#include "experiments/paired_comparison.h"
#include "engine/did_you_mean.h"

#include <algorithm>
#include <map>

#include "experiments/batch.h"
#include "experiments/batch_stats.h"
#include "hunt/errors.h"
#include "engine/number_format.h"
#include "experiments/paired_tests.h"
#include "hunt/world_loader.h"

namespace hunt {

namespace {

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace

PairedSpec parse_paired(const std::string& text) {
  const std::string form =
      "--paired " + text + ": expected KEY=A,B (e.g. team.strategy=bcsla,dsla)";
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw UsageError(form);
  PairedSpec s;
  s.key = text.substr(0, eq);
  std::vector<std::string> values(1);
  int depth = 0;
  char quote = 0;
  for (size_t i = eq + 1; i < text.size(); ++i) {
    const char c = text[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == ',' && depth == 0) {
      values.emplace_back();
      continue;
    }
    values.back() += c;
  }
  if (values.size() != 2 || values[0].empty() || values[1].empty()) throw UsageError(form);
  s.a = values[0];
  s.b = values[1];
  if (s.a == s.b) throw UsageError("--paired " + text + ": A and B are the same value");
  return s;
}

PairedComparison compare_paired(const ResultsTable& t, const PairedSpec& spec) {
  const auto kit = std::find(t.key_names.begin(), t.key_names.end(), spec.key);
  if (kit == t.key_names.end()) {
    const std::string near = did_you_mean(spec.key, t.key_names);
    throw UsageError("--paired: '" + spec.key + "' is not a swept key of results.csv (swept: " +
                     (t.key_names.empty() ? std::string("none") : joined(t.key_names)) + ")" +
                     (near.empty() ? "" : "; did you mean '" + near + "'?"));
  }
  const size_t key = static_cast<size_t>(kit - t.key_names.begin());
  std::vector<std::string> values;  // in grid order
  for (const auto& e : t.episodes)
    if (std::find(values.begin(), values.end(), e.keys[key]) == values.end())
      values.push_back(e.keys[key]);
  for (const std::string* v : {&spec.a, &spec.b})
    if (std::find(values.begin(), values.end(), *v) == values.end())
      throw UsageError("--paired: " + spec.key + " has no value '" + *v +
                       "' in results.csv (values: " + joined(values) + ")");

  PairedComparison c;
  c.spec = spec;
  for (size_t k = 0; k < t.key_names.size(); ++k)
    if (k != key) c.key_names.push_back(t.key_names[k]);
  // The other keys' values → seed → the A and B episodes (the first row of a seed counts).
  struct Sides {
    std::map<uint64_t, const ResultsTable::Episode*> a, b;
  };
  std::vector<std::vector<std::string>> order;  // first appearance = grid order
  std::map<std::vector<std::string>, Sides> groups;
  for (const auto& e : t.episodes) {
    const bool is_a = e.keys[key] == spec.a;
    if (!is_a && e.keys[key] != spec.b) continue;
    std::vector<std::string> other;
    for (size_t k = 0; k < e.keys.size(); ++k)
      if (k != key) other.push_back(e.keys[k]);
    auto [it, fresh] = groups.try_emplace(other);
    if (fresh) order.push_back(other);
    (is_a ? it->second.a : it->second.b).emplace(e.seed, &e);
  }
  for (const auto& other : order) {
    const Sides& s = groups[other];
    PairedRow r;
    r.keys = other;
    std::vector<double> diffs;
    for (const auto& [seed, ea] : s.a) {
      const auto bt = s.b.find(seed);
      if (bt == s.b.end()) continue;
      const ResultsTable::Episode* eb = bt->second;
      ++r.pairs;
      const bool sa = is_success(ea->outcome), sb = is_success(eb->outcome);
      if (sa && sb) {
        ++r.both;
        diffs.push_back(ea->steps - eb->steps);
        r.a_faster += ea->steps < eb->steps;
        r.b_faster += eb->steps < ea->steps;
        r.ties += ea->steps == eb->steps;
      }
      r.a_only += sa && !sb;
      r.b_only += sb && !sa;
    }
    if (!diffs.empty()) r.median_diff = median_of(diffs);
    r.sign_p = sign_test_p(r.a_faster, r.b_faster);
    r.mcnemar_p = mcnemar_p(r.a_only, r.b_only);
    c.rows.push_back(std::move(r));
  }
  return c;
}

std::string paired_csv(const PairedComparison& c) {
  std::string out;
  for (const auto& k : c.key_names) out += csv_field(k) + ",";
  out +=
      "pairs,both_captured,median_diff_steps,a_faster,b_faster,ties,sign_p,a_only,b_only,mcnemar_"
      "p\n";
  for (const auto& r : c.rows) {
    for (const auto& k : r.keys) out += csv_field(k) + ",";
    out += std::to_string(r.pairs) + "," + std::to_string(r.both) + "," +
           (r.median_diff ? fmt_double(*r.median_diff) : std::string()) + "," +
           std::to_string(r.a_faster) + "," + std::to_string(r.b_faster) + "," +
           std::to_string(r.ties) + "," + fmt_double(r.sign_p) + "," + std::to_string(r.a_only) +
           "," + std::to_string(r.b_only) + "," + fmt_double(r.mcnemar_p) + "\n";
  }
  return out;
}

}  // namespace hunt
