#pragma once
// Ranking quality and regret (SPEC sections 3.3 and 5).
//
// nDCG@k: DCG@k = sum over ranks r = 1..min(k, n) of (2^label(order[r-1]) - 1) / log2(r + 1), divided by the
// DCG@k of the ideal order (the candidate set's labels sorted from best to worst). When the ideal DCG is 0 (every
// label has gain 0) no order can be better than another, and nDCG@k is defined as 1.

#include <cstdint>
#include <vector>

namespace coactive {

/// 2^label - 1.
double gain(double label);

/// DCG@k of `order` (candidate indices, best first; at least min(k, n) of them, no repeats) under `labels`
/// (one per candidate, finite and >= 0, e.g. Likert 1-5). Throws std::invalid_argument for k < 1, a short order,
/// a bad or repeated index, or a negative or non-finite label.
double dcgAtK(const std::vector<std::uint32_t>& order, const std::vector<double>& labels, int k);

/// DCG@k of the ideal order of `labels`.
double idealDcgAtK(const std::vector<double>& labels, int k);

/// dcgAtK / idealDcgAtK, in [0, 1]; 1 when the ideal DCG is 0. Same preconditions as dcgAtK.
double ndcgAtK(const std::vector<std::uint32_t>& order, const std::vector<double>& labels, int k);

/// Regret of one round: max of true_scores minus true_scores[chosen], the loss of executing `chosen` instead of
/// the best candidate y* under the user's hidden score s*. Throws std::invalid_argument for an empty set or an
/// index out of range.
double regret(const std::vector<double>& true_scores, std::size_t chosen);

/// The average regret curve REG_T = (1/T) sum_{t=1..T} r_t for T = 1..per_round.size().
std::vector<double> averageRegretCurve(const std::vector<double>& per_round);

}  // namespace coactive
