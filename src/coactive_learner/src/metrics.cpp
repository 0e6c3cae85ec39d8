#include "coactive_learner/metrics.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

namespace coactive {

namespace {

void checkLabels(const std::vector<double>& labels, const char* where) {
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (!std::isfinite(labels[i]) || labels[i] < 0.0) {
      throw std::invalid_argument(std::string(where) + ": labels[" + std::to_string(i) +
                                  "] = " + std::to_string(labels[i]) + " must be finite and non-negative");
    }
  }
}

}  // namespace

double gain(double label) { return std::exp2(label) - 1.0; }

double dcgAtK(const std::vector<std::uint32_t>& order, const std::vector<double>& labels, int k) {
  if (k < 1) throw std::invalid_argument("dcgAtK: k must be at least 1, got " + std::to_string(k));
  checkLabels(labels, "dcgAtK");
  const std::size_t depth = std::min<std::size_t>(static_cast<std::size_t>(k), labels.size());
  if (order.size() < depth) {
    throw std::invalid_argument("dcgAtK: order has " + std::to_string(order.size()) + " entries, need " +
                                std::to_string(depth));
  }
  std::vector<bool> seen(labels.size(), false);
  double dcg = 0.0;
  for (std::size_t r = 0; r < depth; ++r) {
    const std::uint32_t index = order[r];
    if (index >= labels.size() || seen[index]) {
      throw std::invalid_argument("dcgAtK: order[" + std::to_string(r) + "] = " + std::to_string(index) +
                                  " is out of range or repeated");
    }
    seen[index] = true;
    dcg += gain(labels[index]) / std::log2(static_cast<double>(r) + 2.0);
  }
  return dcg;
}

double idealDcgAtK(const std::vector<double>& labels, int k) {
  if (k < 1) throw std::invalid_argument("idealDcgAtK: k must be at least 1, got " + std::to_string(k));
  checkLabels(labels, "idealDcgAtK");
  std::vector<double> sorted = labels;
  std::sort(sorted.begin(), sorted.end(), std::greater<double>());
  const std::size_t depth = std::min<std::size_t>(static_cast<std::size_t>(k), sorted.size());
  double dcg = 0.0;
  for (std::size_t r = 0; r < depth; ++r) dcg += gain(sorted[r]) / std::log2(static_cast<double>(r) + 2.0);
  return dcg;
}

double ndcgAtK(const std::vector<std::uint32_t>& order, const std::vector<double>& labels, int k) {
  const double dcg = dcgAtK(order, labels, k);
  const double ideal = idealDcgAtK(labels, k);
  return ideal > 0.0 ? dcg / ideal : 1.0;
}

double regret(const std::vector<double>& true_scores, std::size_t chosen) {
  if (true_scores.empty()) throw std::invalid_argument("regret: no candidates");
  if (chosen >= true_scores.size()) {
    throw std::invalid_argument("regret: chosen index " + std::to_string(chosen) + " out of range");
  }
  return *std::max_element(true_scores.begin(), true_scores.end()) - true_scores[chosen];
}

std::vector<double> averageRegretCurve(const std::vector<double>& per_round) {
  std::vector<double> curve(per_round.size());
  double sum = 0.0;
  for (std::size_t t = 0; t < per_round.size(); ++t) {
    sum += per_round[t];
    curve[t] = sum / static_cast<double>(t + 1);
  }
  return curve;
}

}  // namespace coactive
