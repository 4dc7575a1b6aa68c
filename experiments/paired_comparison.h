// paired.csv: two values of one swept key (two strategies, say) compared seed by seed at
// every combination of the other swept keys. Matching on the seed pairs the episodes that
// share their random draws, so the comparison is not blurred by seed-to-seed variation.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hunt/results_table.h"

namespace hunt {

struct PairedSpec {
  std::string key, a, b;
};

// Parses `KEY=A,B`; a comma inside brackets or quotes belongs to a value
// (evader.pose=[4, 0, 180],[8, 0, 180]). Throws UsageError.
PairedSpec parse_paired(const std::string& text);

struct PairedRow {
  std::vector<std::string> keys;              // the other swept keys' values
  long pairs = 0;                             // seeds run with both A and B
  long both = 0;                              // pairs where both succeeded
  std::optional<double> median_diff;          // median of A − B steps over `both`
  long a_faster = 0, b_faster = 0, ties = 0;  // over `both`
  long a_only = 0, b_only = 0;                // pairs where only one succeeded
  double sign_p = 1.0, mcnemar_p = 1.0;
};

struct PairedComparison {
  PairedSpec spec;
  std::vector<std::string> key_names;  // the other swept keys
  std::vector<PairedRow> rows;         // in grid order
};

// Throws UsageError when spec.key is not a swept key or A or B is not one of its values.
PairedComparison compare_paired(const ResultsTable& t, const PairedSpec& spec);

std::string paired_csv(const PairedComparison& c);

}  // namespace hunt
