#include "coactive_demo/demo_user.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "coactive_learner/metrics.h"

namespace coactive {
namespace demo {
namespace {

sim::FeedbackSettings rerankSettings(const DemoUserSettings& s, const sim::UserProfile& profile) {
  sim::FeedbackSettings f;
  f.judgement_noise = s.judgement_noise;
  f.max_scan = std::max(1, s.shown_paths - 1);
  f.stop_when_satisfied = true;
  f.satisfied_score = profile.satisfied_score;
  return sim::protocolSettings(s.protocol, f);
}

/// The perceived margin a push or correction must beat the top by under the person's protocol: the protocol's own
/// re-rank margin (feedback.h's protocolSettings), so clicks and pushes follow one rule.
double requiredImprovement(const DemoUserSettings& s) {
  return sim::protocolSettings(s.protocol, sim::FeedbackSettings()).min_improvement;
}

sim::CorrectionSettings correctionSettings(const DemoUserSettings& s) {
  sim::CorrectionSettings c;
  c.judgement_noise = s.judgement_noise;
  c.min_improvement = requiredImprovement(s);
  return c;
}

}  // namespace

sim::WaypointCorrector handCorrector(CoactiveServices& services, const Scene& scene) {
  return [&services, &scene](const Trajectory& t, const CorrectionRequest& request) {
    CorrectionRequest by_hand = request;
    by_hand.stop_at_contact = true;
    Result<CorrectionResult> corrected = services.correctWaypoints(scene, t, by_hand);
    return corrected.ok() ? Result<Trajectory>(std::move(corrected->trajectory))
                          : Result<Trajectory>(corrected.status());
  };
}

PushPreview zeroGPush(const sim::WaypointCorrector& corrector) {
  return [&corrector](const Trajectory& shown, const std::vector<WaypointTarget>& targets) {
    if (targets.empty() || targets.front().waypoint == 0) {
      return Result<Trajectory>(
          Status::error(StatusCode::kInvalidArgument, "a push needs targets after the first waypoint"));
    }
    CorrectionRequest request;
    request.targets = targets;
    request.span_begin = targets.front().waypoint - 1;
    request.span_end = shown.size() - 1;
    return corrector(shown, request);
  };
}

bool visiblyMoved(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to) {
  return (from.translation() - to.translation()).norm() >= kVisibleTranslation ||
         Eigen::AngleAxisd(to.rotation() * from.rotation().transpose()).angle() >= kVisibleRotation;
}

const char* decisionName(Decision::Kind kind) {
  switch (kind) {
    case Decision::Kind::kSatisfied:
      return "satisfied";
    case Decision::Kind::kPrefer:
      return "prefer";
    case Decision::Kind::kShowOthers:
      return "show_others";
    case Decision::Kind::kCorrect:
      return "correct";
    case Decision::Kind::kGiveUp:
      return "give_up";
  }
  return "?";
}

Result<DemoUser> DemoUser::create(const DemoUserSettings& settings, sim::JointLimitTable limits) {
  Result<sim::UserProfile> profile = sim::userProfileByName(settings.profile);
  if (!profile.ok()) return profile.status();
  if (settings.max_feedbacks_per_task < 1 || settings.shown_paths < 2 || !(settings.judgement_noise >= 0.0)) {
    return Status::error(StatusCode::kInvalidArgument,
                         "demo user settings: max_feedbacks_per_task >= 1, shown_paths >= 2, judgement_noise >= 0");
  }
  return DemoUser(settings, sim::SimulatedExpert(profile.value(), std::move(limits)));
}

DemoUser::DemoUser(const DemoUserSettings& settings, sim::SimulatedExpert expert)
    : settings_(settings),
      expert_(std::move(expert)),
      rerank_(sim::RerankStrategy::kClickOneToReplaceTop, rerankSettings(settings, expert_.profile())),
      correction_(expert_, correctionSettings(settings)),
      rng_(settings.seed) {}

RankingQuality DemoUser::judge(const Scene& scene, const std::vector<Trajectory>& ranked) const {
  std::vector<double> labels;
  std::vector<std::uint32_t> order;
  RankingQuality quality;
  quality.best_score = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ranked.size(); ++i) {
    const double s = expert_.score(scene, ranked[i]);
    labels.push_back(sim::likertLabel(s));
    order.push_back(static_cast<std::uint32_t>(i));
    if (s > quality.best_score) {
      quality.best_score = s;
      quality.best_rank = static_cast<int>(i) + 1;
    }
    if (i == 0) quality.top_score = s;
  }
  quality.top_label = static_cast<int>(labels.front());
  quality.ndcg_at_1 = ndcgAtK(order, labels, 1);
  quality.ndcg_at_3 = ndcgAtK(order, labels, 3);
  return quality;
}

Decision DemoUser::decide(const Scene& scene, const std::vector<Trajectory>& ranked, int feedbacks,
                          const sim::WaypointCorrector& corrector, const PushPreview* push, bool others_available) {
  Decision decision;
  if (ranked.empty()) {
    decision.reason = "nothing is shown";
    return decision;
  }
  const std::size_t shown = std::min<std::size_t>(static_cast<std::size_t>(settings_.shown_paths), ranked.size());
  std::vector<double> scores;
  std::vector<int> order;
  for (std::size_t i = 0; i < shown; ++i) {
    scores.push_back(expert_.score(scene, ranked[i]));
    order.push_back(static_cast<int>(i));
  }
  const sim::FeedbackResponse response = rerank_.respond(scores, order, rng_);
  if (response.outcome == sim::FeedbackResponse::Outcome::kSatisfied) {
    decision.kind = Decision::Kind::kSatisfied;
    decision.reason = "the top trajectory looks good enough";
    return decision;
  }
  if (feedbacks >= settings_.max_feedbacks_per_task) {
    decision.reason = "no satisfying trajectory after " + std::to_string(feedbacks) + " feedbacks";
    return decision;
  }
  if (response.outcome == sim::FeedbackResponse::Outcome::kBetter) {
    decision.kind = Decision::Kind::kPrefer;
    decision.rank = response.better + 1;
    decision.reason = "rank " + std::to_string(decision.rank) + " looks better than the top";
    return decision;
  }
  const auto showOthers = [&](const std::string& why) {
    decision.kind = Decision::Kind::kShowOthers;
    decision.reason = why + "; other paths may";
    return decision;
  };
  if (others_available && settings_.browse_before_correcting) return showOthers("no shown path looks better");
  int targets = 0, failures = 0;
  for (int attempt = 0; attempt < kCorrectionAttempts; ++attempt) {
    const sim::CorrectionResponse correction = correction_.respond(scene, ranked.front(), corrector, rng_);
    targets += correction.targets;
    failures += correction.corrector_failures;
    if (correction.outcome != sim::FeedbackResponse::Outcome::kBetter || correction.waypoint <= 0) break;
    if (push) {
      if (choosePush(scene, ranked.front(), correction, *push, &decision)) return decision;
      continue;
    }
    // A hand shows one place: of the waypoints the correction moved, the one it moved most.
    std::size_t j = static_cast<std::size_t>(correction.waypoint);
    double farthest = -1.0;
    for (std::size_t k : correction.moved) {
      if (k >= correction.corrected.size() || k >= ranked.front().size()) continue;
      const double d =
          (correction.corrected.waypoints[k].tool.translation() - ranked.front().waypoints[k].tool.translation())
              .norm();
      if (d > farthest) {
        farthest = d;
        j = k;
      }
    }
    if (j >= correction.corrected.size() || j >= ranked.front().size()) break;
    // A person can only show a correction that moves the wrist visibly; a "better" look at an unchanged pose is
    // judgement noise, so they look again.
    if (!visiblyMoved(ranked.front().waypoints[j].tool, correction.corrected.waypoints[j].tool)) continue;
    decision.kind = Decision::Kind::kCorrect;
    decision.waypoint = j;
    decision.corrected = correction.corrected;
    decision.reason = "waypoint " + std::to_string(j) + " of the top should move";
    return decision;
  }
  const std::string tried =
      "(" + std::to_string(targets) + " targets tried, " + std::to_string(failures) + " unreachable)";
  if (others_available) return showOthers("no shown path and no waypoint correction looks better " + tried);
  decision.reason = "no shown path and no waypoint correction looks better " + tried;
  return decision;
}

double DemoUser::perceived(const Scene& scene, const Trajectory& trajectory) {
  std::normal_distribution<double> noise(0.0, settings_.judgement_noise);
  return expert_.score(scene, trajectory) + (settings_.judgement_noise > 0.0 ? noise(rng_) : 0.0);
}

bool DemoUser::choosePush(const Scene& scene, const Trajectory& top, const sim::CorrectionResponse& correction,
                          const PushPreview& push, Decision* decision) {
  // The interior waypoints the correction moved visibly, in path order, and the farthest moved of them.
  std::vector<std::size_t> stretch;
  std::vector<std::pair<double, std::size_t>> by_distance;
  for (std::size_t k : correction.moved) {
    if (k == 0 || k + 1 >= top.size() || k >= correction.corrected.size()) continue;
    if (!visiblyMoved(top.waypoints[k].tool, correction.corrected.waypoints[k].tool)) continue;
    stretch.push_back(k);
    by_distance.emplace_back(
        (correction.corrected.waypoints[k].tool.translation() - top.waypoints[k].tool.translation()).norm(), k);
  }
  std::sort(stretch.begin(), stretch.end());
  stretch.erase(std::unique(stretch.begin(), stretch.end()), stretch.end());
  std::sort(by_distance.rbegin(), by_distance.rend());
  if (by_distance.size() > static_cast<std::size_t>(kPushCandidates)) by_distance.resize(kPushCandidates);
  // The pushes a person can give: held over the whole stretch, or at one of the places moved most.
  std::vector<std::vector<std::size_t>> pushes;
  if (stretch.size() > 1) pushes.push_back(stretch);
  for (const auto& [distance, k] : by_distance) pushes.push_back({k});

  const double margin = requiredImprovement(settings_);
  double best_seen = perceived(scene, top) + margin;
  for (const std::vector<std::size_t>& waypoints : pushes) {
    std::vector<WaypointTarget> targets;
    for (std::size_t k : waypoints)
      targets.push_back(WaypointTarget::toolPose(k, correction.corrected.waypoints[k].tool));
    Result<Trajectory> pushed = push(top, targets);
    if (!pushed.ok()) continue;
    const double seen = perceived(scene, pushed.value());
    if (seen <= best_seen) continue;
    // kJnd: a person pushes only where they are sure: a second look at both must show the margin again.
    if (margin > 0.0 && perceived(scene, pushed.value()) < perceived(scene, top) + margin) continue;
    best_seen = seen;
    decision->kind = Decision::Kind::kCorrect;
    decision->waypoint = waypoints.front();
    decision->push_waypoints = waypoints;
    decision->corrected = std::move(pushed).value();
    decision->reason = waypoints.size() > 1
                           ? "a push held over waypoints " + std::to_string(waypoints.front()) + "-" +
                                 std::to_string(waypoints.back()) + " of the top makes it better"
                           : "a push at waypoint " + std::to_string(waypoints.front()) + " of the top makes it better";
  }
  return decision->kind == Decision::Kind::kCorrect;
}

std::size_t nearestWaypoint(const std::vector<std::size_t>& candidates, std::size_t waypoint) {
  if (candidates.empty()) return waypoint;
  return *std::min_element(candidates.begin(), candidates.end(), [&](std::size_t a, std::size_t b) {
    const auto da = a > waypoint ? a - waypoint : waypoint - a;
    const auto db = b > waypoint ? b - waypoint : waypoint - b;
    return da < db;
  });
}

Eigen::Matrix<double, 6, 1> guidingWrench(const Eigen::Isometry3d& wrist, const Eigen::Isometry3d& target,
                                          double force_gain, double torque_gain, double max_force, double max_torque) {
  Eigen::Vector3d force = force_gain * (target.translation() - wrist.translation());
  const Eigen::AngleAxisd turn(target.rotation() * wrist.rotation().transpose());
  Eigen::Vector3d torque = torque_gain * turn.angle() * turn.axis();
  if (force.norm() > max_force) force *= max_force / force.norm();
  if (torque.norm() > max_torque) torque *= max_torque / torque.norm();
  Eigen::Matrix<double, 6, 1> wrench;
  wrench << force, torque;
  return wrench;
}

}  // namespace demo
}  // namespace coactive
