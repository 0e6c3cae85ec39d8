#pragma once
// Simulated re-rank feedback (the paper's Section 6.2 variants) from a user's own noisy judgement, and the
// measurement of how alpha-informative a stream of feedback is.
//
// Judgement: whenever the user looks at a candidate during one feedback round, they perceive
//     s_hat(y) = s*(y) + eps,   eps ~ Normal(0, judgement_noise), drawn once per candidate per round
// from the caller's seeded generator (so one round's comparisons are consistent, and rounds differ).
//
// Strategies (candidates are indices into the caller's candidate set; `order` is the learner's ranking, best first):
// - click-one-to-replace-top: scans order[1], order[2], ... (at most max_scan of them) and clicks the first whose
//   s_hat exceeds s_hat(top) + min_improvement;
// - click-one-from-5: the top `shown` (5) are shown; clicks the one with the highest s_hat if that is not the top
//   and exceeds s_hat(top) + min_improvement;
// - approximate-argmax: `shown` (5) candidates other than the top are drawn uniformly at random; clicks the one with
//   the highest s_hat if it exceeds s_hat(top) + min_improvement.
// Before any of that, when stop_when_satisfied is set and s_hat(top) >= satisfied_score, the user is satisfied.
//
// User protocols (UserProtocol). "paper" is the behaviour above with min_improvement 0: the users of every result up
// to round 6 of results/eval, kept so that those numbers stay reproducible. "jnd" models how people judge, and was
// decided before it was ever run (results/eval/analysis.md, "Decided before running"):
// - A just-noticeable difference of kJustNoticeableDifference = 0.10 on s*, absolute: the expert's Likert labels are
//   fixed absolute bands of s* (kLikertThresholds: 0.40, 0.30 and 0.20 wide for labels 2, 3, 4), and 0.10 is half the
//   narrowest of them, the difference at which two motions still get the same label as often as not. A trajectory
//   "looks better" only when s_hat(y) >= s_hat(top) + 0.10 (min_improvement = the JND).
// - A person clicks what they are sure of: a trajectory that looks better is watched again beside the top (a second,
//   independent look at both) and clicked only if it looks better by the JND again (confirm_before_click). In the
//   marker interface that is the replay before the click.
// - Abstaining: when nothing shown looks better by the JND, the user gives no feedback that round (kNoBetter).
// - Satisfied means that nothing shown looks better and the top is acceptable to the profile (s_hat(top) >=
//   satisfied_score): the user first looks at what is shown (satisfied_needs_no_better), so a satisfied user who
//   sees a clearly better motion still clicks it.
// The judgement noise (0.05), the strategies, s* and its labels are the same in both protocols.
//
// Thread safety: everything here is a value type or a pure function; share nothing but the rng you pass.

#include <optional>
#include <random>
#include <string>
#include <vector>

#include "coactive_core/status.h"

namespace coactive {
namespace sim {

/// kIdealArgmax is a reference, not a user: the candidate with the highest true s* whenever it beats the top
/// (alpha = 1 feedback, no judgement noise); Table 1's `tpp_ideal_feedback` row learns from it.
enum class RerankStrategy { kClickOneToReplaceTop = 0, kClickOneFromFive, kApproximateArgmax, kIdealArgmax };
/// "click_one_to_replace_top", "click_one_from_5", "approximate_argmax", "ideal_argmax".
const char* strategyName(RerankStrategy strategy);
std::optional<RerankStrategy> strategyFromName(const std::string& name);

/// The named user protocols; see the header comment.
enum class UserProtocol { kPaper = 0, kJnd };
/// "paper", "jnd".
const char* protocolName(UserProtocol protocol);
std::optional<UserProtocol> protocolFromName(const std::string& name);
/// The "jnd" protocol's just-noticeable difference on s*.
constexpr double kJustNoticeableDifference = 0.10;

struct FeedbackSettings {
  double judgement_noise = 0.05;  ///< standard deviation of the per-comparison noise on s*, >= 0
  int shown = 5;                  ///< trajectories shown by click-one-from-5 / drawn by approximate-argmax, >= 2
  int max_scan = 0;               ///< click-one-to-replace-top looks at most this many below the top; 0 = all
  double min_improvement = 0.0;   ///< perceived margin a trajectory must beat the top by, >= 0
  bool stop_when_satisfied = false;
  double satisfied_score = -0.10;  ///< perceived s* at or above which the user accepts the top
  /// A trajectory that looks better by min_improvement is looked at again beside the top (fresh perceptions of both)
  /// and clicked only if it looks better by min_improvement again.
  bool confirm_before_click = false;
  /// Satisfied only when nothing shown looks better (checked after the scan) and the top is acceptable; otherwise
  /// (the paper protocol) an acceptable top ends the round before anything else is looked at.
  bool satisfied_needs_no_better = false;

  /// kInvalidArgument naming the field when a value is out of range.
  Status validate() const;
};

/// `base` with the protocol's judgement: kPaper returns it as it is; kJnd sets min_improvement to the JND,
/// confirm_before_click and satisfied_needs_no_better (noise, shown, max_scan and the satisfaction fields kept).
FeedbackSettings protocolSettings(UserProtocol protocol, FeedbackSettings base);

/// What the user did in one round.
struct FeedbackResponse {
  enum class Outcome { kBetter, kSatisfied, kNoBetter };
  Outcome outcome = Outcome::kNoBetter;
  int better = -1;    ///< candidate index of the clicked trajectory (kBetter only)
  int shown = -1;     ///< candidate index of the top trajectory the user judged against
  int inspected = 0;  ///< how many candidates the user looked at, the top included
};

const char* outcomeName(FeedbackResponse::Outcome outcome);

/// One user's noisy perception of s*.
class UserJudgement {
 public:
  explicit UserJudgement(double noise_sd) : noise_sd_(noise_sd) {}
  double perceive(double true_score, std::mt19937& rng) const;
  double noise() const { return noise_sd_; }

 private:
  double noise_sd_;
};

/// A re-rank feedback simulator of one strategy.
class RerankSimulator {
 public:
  /// `settings` must validate.
  RerankSimulator(RerankStrategy strategy, FeedbackSettings settings);

  /// `true_scores[i]` is s* of candidate i; `order` the predicted ranking (a permutation of 0..n-1 or a prefix of
  /// one). An empty order gives kNoBetter with shown = -1.
  FeedbackResponse respond(const std::vector<double>& true_scores, const std::vector<int>& order,
                           std::mt19937& rng) const;

  RerankStrategy strategy() const { return strategy_; }
  const FeedbackSettings& settings() const { return settings_; }

 private:
  RerankStrategy strategy_;
  FeedbackSettings settings_;
  UserJudgement judgement_;
};

/// Summary of how alpha-informative a run of feedback was, from true scores only.
///
/// For feedback round t let shown_t = s*(top), fb_t = s*(feedback trajectory) (= shown_t when the user gave none),
/// best_t = max s* over the candidate set; gap_t = best_t - shown_t >= 0 and gain_t = fb_t - shown_t.
/// The paper's expected alpha-informative condition is E[gain_t] >= alpha * gap_t - xi_t. We estimate
///   alpha = sum_t gain_t / sum_t gap_t              (rounds with gap_t > 0; the ratio of the expectations),
///   xi_t  = max(0, alpha * gap_t - gain_t)          (the slack each round needs at that alpha),
/// and report mean and max xi_t over all rounds, the smallest per-round ratio gain_t / gap_t (the alpha that would
/// need no slack at all), the share of rounds whose feedback was truly worse than the top (gain_t < 0), and the
/// share of the feedbacks themselves (rounds without feedback left out) that were truly worse than the top.
struct Informativeness {
  int rounds = 0;
  int informative_rounds = 0;  ///< rounds with gap_t > 0
  double alpha = 0.0;
  double mean_slack = 0.0;
  double max_slack = 0.0;
  double min_ratio = 0.0;
  double worse_share = 0.0;
  int feedbacks = 0;                  ///< rounds in which the user gave feedback
  double worse_feedback_share = 0.0;  ///< of those, the share whose trajectory was truly worse than the top
  double mean_gap = 0.0;
  double mean_gain = 0.0;
  /// Mean over the feedbacks of |delta phi_obj|^2 / |delta phi|^2 (delta phi = phi(feedback) - phi(top), phi_obj the
  /// object band-power block): how much of what TPP learns from them is the object's motion spectrum. NaN when no
  /// feedback was measured.
  double object_share = 0.0;
  int measured_feedbacks = 0;  ///< feedbacks whose share was measured
};

/// Accumulates rounds; not thread-safe.
class InformativenessMeter {
 public:
  /// One round: true s* of the shown top, of the feedback (pass `shown` when there was none), and of the best;
  /// `gave_feedback` says whether the user gave any.
  void add(double shown, double feedback, double best, bool gave_feedback);
  /// One feedback's |delta phi_obj|^2 / |delta phi|^2 (the evaluation measures it; this library knows no features).
  void addObjectShare(double share);
  Informativeness summary() const;
  void merge(const InformativenessMeter& other);
  std::size_t size() const { return gaps_.size(); }

 private:
  std::vector<double> gaps_;
  std::vector<double> gains_;
  std::vector<bool> gave_;
  std::vector<double> object_shares_;
};

}  // namespace sim
}  // namespace coactive
