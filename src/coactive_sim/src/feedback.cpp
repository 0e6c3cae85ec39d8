#include "coactive_sim/feedback.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace coactive {
namespace sim {
namespace {

Status fieldError(const std::string& field, const std::string& why) {
  return Status::error(StatusCode::kInvalidArgument, "feedback settings: " + field + " " + why);
}

}  // namespace

const char* strategyName(RerankStrategy strategy) {
  switch (strategy) {
    case RerankStrategy::kClickOneToReplaceTop:
      return "click_one_to_replace_top";
    case RerankStrategy::kClickOneFromFive:
      return "click_one_from_5";
    case RerankStrategy::kApproximateArgmax:
      return "approximate_argmax";
    case RerankStrategy::kIdealArgmax:
      return "ideal_argmax";
  }
  return "unknown";
}

std::optional<RerankStrategy> strategyFromName(const std::string& name) {
  for (RerankStrategy s : {RerankStrategy::kClickOneToReplaceTop, RerankStrategy::kClickOneFromFive,
                           RerankStrategy::kApproximateArgmax, RerankStrategy::kIdealArgmax}) {
    if (name == strategyName(s)) return s;
  }
  return std::nullopt;
}

const char* protocolName(UserProtocol protocol) {
  switch (protocol) {
    case UserProtocol::kPaper:
      return "paper";
    case UserProtocol::kJnd:
      return "jnd";
  }
  return "unknown";
}

std::optional<UserProtocol> protocolFromName(const std::string& name) {
  for (UserProtocol p : {UserProtocol::kPaper, UserProtocol::kJnd}) {
    if (name == protocolName(p)) return p;
  }
  return std::nullopt;
}

FeedbackSettings protocolSettings(UserProtocol protocol, FeedbackSettings base) {
  if (protocol == UserProtocol::kJnd) {
    base.min_improvement = kJustNoticeableDifference;
    base.confirm_before_click = true;
    base.satisfied_needs_no_better = true;
  }
  return base;
}

const char* outcomeName(FeedbackResponse::Outcome outcome) {
  switch (outcome) {
    case FeedbackResponse::Outcome::kBetter:
      return "better";
    case FeedbackResponse::Outcome::kSatisfied:
      return "satisfied";
    case FeedbackResponse::Outcome::kNoBetter:
      return "no_better";
  }
  return "unknown";
}

Status FeedbackSettings::validate() const {
  if (!std::isfinite(judgement_noise) || judgement_noise < 0.0) {
    return fieldError("judgement_noise", "must be finite and >= 0");
  }
  if (shown < 2) return fieldError("shown", "must be >= 2");
  if (max_scan < 0) return fieldError("max_scan", "must be >= 0 (0 = all)");
  if (!std::isfinite(min_improvement) || min_improvement < 0.0) {
    return fieldError("min_improvement", "must be finite and >= 0");
  }
  if (!std::isfinite(satisfied_score)) return fieldError("satisfied_score", "must be finite");
  return Status::success();
}

double UserJudgement::perceive(double true_score, std::mt19937& rng) const {
  if (noise_sd_ <= 0.0) return true_score;
  std::normal_distribution<double> noise(0.0, noise_sd_);
  return true_score + noise(rng);
}

RerankSimulator::RerankSimulator(RerankStrategy strategy, FeedbackSettings settings)
    : strategy_(strategy), settings_(settings), judgement_(settings.judgement_noise) {}

FeedbackResponse RerankSimulator::respond(const std::vector<double>& true_scores, const std::vector<int>& order,
                                          std::mt19937& rng) const {
  FeedbackResponse response;
  const int n = static_cast<int>(true_scores.size());
  std::vector<int> ranked;
  ranked.reserve(order.size());
  for (int i : order) {
    if (i >= 0 && i < n) ranked.push_back(i);
  }
  if (ranked.empty()) return response;

  std::vector<double> perceived(n, std::numeric_limits<double>::quiet_NaN());
  auto look = [&](int i) {
    if (std::isnan(perceived[i])) {
      perceived[i] = judgement_.perceive(true_scores[i], rng);
      ++response.inspected;
    }
    return perceived[i];
  };

  const int top = ranked.front();
  response.shown = top;
  const double top_score = look(top);
  const bool acceptable = settings_.stop_when_satisfied && top_score >= settings_.satisfied_score;
  if (acceptable && !settings_.satisfied_needs_no_better) {
    response.outcome = FeedbackResponse::Outcome::kSatisfied;
    return response;
  }
  const double bar = top_score + settings_.min_improvement;
  // The second look before a click: fresh perceptions of the candidate and of the top.
  auto confirmed = [&](int i) {
    if (!settings_.confirm_before_click) return true;
    const double again = judgement_.perceive(true_scores[i], rng);
    const double top_again = judgement_.perceive(true_scores[top], rng);
    return again > top_again + settings_.min_improvement;
  };
  auto click = [&](int i) {
    response.outcome = FeedbackResponse::Outcome::kBetter;
    response.better = i;
    return response;
  };
  auto nothing_better = [&]() {
    if (acceptable) response.outcome = FeedbackResponse::Outcome::kSatisfied;
    return response;
  };

  std::vector<int> pool;
  switch (strategy_) {
    case RerankStrategy::kIdealArgmax: {
      int best = top;
      for (int i = 0; i < n; ++i) {
        if (true_scores[i] > true_scores[best]) best = i;
      }
      if (best != top) return click(best);
      return nothing_better();
    }
    case RerankStrategy::kClickOneToReplaceTop: {
      const int below = static_cast<int>(ranked.size()) - 1;
      const int limit = settings_.max_scan > 0 ? std::min(below, settings_.max_scan) : below;
      for (int k = 1; k <= limit; ++k) {
        if (look(ranked[k]) > bar && confirmed(ranked[k])) return click(ranked[k]);
      }
      return nothing_better();
    }
    case RerankStrategy::kClickOneFromFive: {
      const int count = std::min<int>(settings_.shown, static_cast<int>(ranked.size()));
      pool.assign(ranked.begin() + 1, ranked.begin() + count);
      break;
    }
    case RerankStrategy::kApproximateArgmax: {
      std::vector<int> others;
      others.reserve(n);
      for (int i = 0; i < n; ++i) {
        if (i != top) others.push_back(i);
      }
      const int draws = std::min<int>(settings_.shown, static_cast<int>(others.size()));
      for (int k = 0; k < draws; ++k) {
        std::uniform_int_distribution<int> pick(k, static_cast<int>(others.size()) - 1);
        std::swap(others[k], others[pick(rng)]);
      }
      pool.assign(others.begin(), others.begin() + draws);
      break;
    }
  }
  // The best-looking trajectory above the bar; when its second look fails, the next best-looking one.
  std::vector<std::pair<double, int>> above;
  for (int i : pool) {
    const double s = look(i);
    if (s > bar) above.emplace_back(s, i);
  }
  std::stable_sort(above.begin(), above.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (const auto& candidate : above) {
    if (confirmed(candidate.second)) return click(candidate.second);
  }
  return nothing_better();
}

void InformativenessMeter::add(double shown, double feedback, double best, bool gave_feedback) {
  if (!std::isfinite(shown) || !std::isfinite(feedback) || !std::isfinite(best)) return;
  gaps_.push_back(std::max(0.0, best - shown));
  gains_.push_back(feedback - shown);
  gave_.push_back(gave_feedback);
}

void InformativenessMeter::addObjectShare(double share) {
  if (std::isfinite(share)) object_shares_.push_back(share);
}

void InformativenessMeter::merge(const InformativenessMeter& other) {
  gaps_.insert(gaps_.end(), other.gaps_.begin(), other.gaps_.end());
  gains_.insert(gains_.end(), other.gains_.begin(), other.gains_.end());
  gave_.insert(gave_.end(), other.gave_.begin(), other.gave_.end());
  object_shares_.insert(object_shares_.end(), other.object_shares_.begin(), other.object_shares_.end());
}

Informativeness InformativenessMeter::summary() const {
  constexpr double kEps = 1e-12;
  Informativeness s;
  s.measured_feedbacks = static_cast<int>(object_shares_.size());
  s.object_share = std::numeric_limits<double>::quiet_NaN();
  if (!object_shares_.empty()) {
    s.object_share = 0.0;
    for (double share : object_shares_) s.object_share += share;
    s.object_share /= static_cast<double>(object_shares_.size());
  }
  s.rounds = static_cast<int>(gaps_.size());
  if (s.rounds == 0) return s;
  double gap_sum = 0.0;
  double gain_sum = 0.0;
  double min_ratio = std::numeric_limits<double>::infinity();
  int worse = 0;
  int worse_feedbacks = 0;
  for (std::size_t t = 0; t < gaps_.size(); ++t) {
    s.mean_gap += gaps_[t];
    s.mean_gain += gains_[t];
    if (gains_[t] < -kEps) ++worse;
    if (gave_[t]) {
      ++s.feedbacks;
      if (gains_[t] < -kEps) ++worse_feedbacks;
    }
    if (gaps_[t] > kEps) {
      ++s.informative_rounds;
      gap_sum += gaps_[t];
      gain_sum += gains_[t];
      min_ratio = std::min(min_ratio, gains_[t] / gaps_[t]);
    }
  }
  s.mean_gap /= s.rounds;
  s.mean_gain /= s.rounds;
  s.worse_share = static_cast<double>(worse) / s.rounds;
  s.worse_feedback_share = s.feedbacks > 0 ? static_cast<double>(worse_feedbacks) / s.feedbacks : 0.0;
  s.alpha = gap_sum > kEps ? gain_sum / gap_sum : 0.0;
  s.min_ratio = std::isfinite(min_ratio) ? min_ratio : 0.0;
  for (std::size_t t = 0; t < gaps_.size(); ++t) {
    const double slack = std::max(0.0, s.alpha * gaps_[t] - gains_[t]);
    s.mean_slack += slack;
    s.max_slack = std::max(s.max_slack, slack);
  }
  s.mean_slack /= s.rounds;
  return s;
}

}  // namespace sim
}  // namespace coactive
