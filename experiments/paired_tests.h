// Exact tests for two strategies run on the same seeds (paired episodes): they use only
// which of each pair did better, so no distribution of the step counts is assumed.
#pragma once

namespace hunt {

// Exact two-sided binomial p-value for k of n under p = 1/2: min(1, 2·P(X ≤ min(k, n−k))).
// 1 when n = 0 (nothing to test).
double binomial_two_sided_p(long k, long n);

// Sign test: of the pairs that differ (ties dropped), `a_better` favour A and `b_better` B.
double sign_test_p(long a_better, long b_better);

// Exact McNemar test: the binomial test on the discordant pairs (only A succeeded: a_only;
// only B: b_only); the concordant pairs carry no information about the difference.
double mcnemar_p(long a_only, long b_only);

}  // namespace hunt
