#include "coactive_markers/session.h"

#include <algorithm>
#include <map>

namespace coactive {
namespace markers {
namespace {

Status checkRanking(const TrajectoryRanking& ranking, std::size_t num_candidates) {
  if (ranking.order.size() != num_candidates) {
    return Status::error(StatusCode::kInternalError, "ranking.order has " + std::to_string(ranking.order.size()) +
                                                         " entries for " + std::to_string(num_candidates) +
                                                         " candidates");
  }
  std::vector<bool> seen(num_candidates, false);
  for (std::size_t index : ranking.order) {
    if (index >= num_candidates || seen[index]) {
      return Status::error(StatusCode::kInternalError,
                           "ranking.order is not a permutation (entry " + std::to_string(index) + ")");
    }
    seen[index] = true;
  }
  return Status::success();
}

}  // namespace

InteractionSession::InteractionSession(CoactiveServices& services, SessionSettings settings)
    : services_(services), settings_(std::move(settings)) {}

Status InteractionSession::startTask(const Scene& scene, std::uint32_t seed) {
  SamplingSettings sampling = settings_.sampling;
  sampling.seed = seed;
  Result<std::vector<Trajectory>> sampled = services_.sampleTrajectories(scene, sampling);
  if (!sampled.ok()) return sampled.status();
  if (sampled->empty()) return Status::error(StatusCode::kPlanningFailed, "the planner returned no trajectories");
  std::vector<Trajectory> candidates = std::move(sampled).value();
  const std::size_t num_sampled = candidates.size();
  const std::string kept_note = addKeptCorrections(scene, &candidates);
  Result<TrajectoryRanking> ranking = services_.rankTrajectories(settings_.profile, scene, candidates);
  if (!ranking.ok()) return ranking.status();
  Status valid = checkRanking(ranking.value(), candidates.size());
  if (!valid.ok()) return valid;

  scene_ = scene;
  candidates_ = std::move(candidates);
  kept_ids_.clear();
  for (std::size_t i = num_sampled; i < candidates_.size(); ++i) kept_ids_.push_back(candidates_[i].id);
  ranking_ = std::move(ranking).value();
  page_ = 0;
  proposed_ids_.clear();
  proposal_seeds_.clear();
  passed_over_seeds_.clear();
  corrected_ids_.clear();
  to_refine_.reset();
  correction_.reset();
  preview_.reset();
  feedback_count_ = 0;
  ++revision_;
  const std::string proposed_note = ranking_.weight_version > 0 ? proposeAndRerank() : "";
  return Status::success("task " + scene.id + ": " + std::to_string(num_sampled) + " sampled candidates" + kept_note +
                         proposed_note);
}

std::string InteractionSession::proposeAndRerank() {
  if (settings_.propose_seeds <= 0 || !hasTask()) return "";
  const auto proposed = [&](const std::string& id) {
    return std::find(proposed_ids_.begin(), proposed_ids_.end(), id) != proposed_ids_.end();
  };
  std::vector<Trajectory> seeds;
  std::vector<std::vector<std::size_t>> held;
  proposalSeeds(&seeds, &held);
  to_refine_.reset();  // one refinement per correction; after other feedback the robot's own candidates again
  if (seeds.empty()) return "";
  Result<std::vector<Trajectory>> proposals = services_.proposeTrajectories(
      settings_.profile, *scene_, seeds, held, settings_.sampling.seed + static_cast<std::uint32_t>(feedback_count_));
  if (!proposals.ok()) return "; no proposals (" + proposals.status().message + ")";
  // The new proposals replace the earlier ones: they say what the robot believes now, and the shown paths stay
  // as diverse as the sampled seeds they come from.
  const std::vector<Trajectory> before = candidates_;
  const std::vector<std::string> proposed_before = proposed_ids_;
  const std::map<std::string, std::string> seeds_before = proposal_seeds_;
  candidates_.erase(
      std::remove_if(candidates_.begin(), candidates_.end(), [&](const Trajectory& t) { return proposed(t.id); }),
      candidates_.end());
  proposed_ids_.clear();
  proposal_seeds_.clear();
  for (Trajectory& t : proposals.value()) {
    if (!candidates_.empty() && t.size() != candidates_.front().size()) continue;
    const std::string seed_id = proposalSeed(seeds, t.id);
    t.id = uniqueId(candidates_, t.id);
    proposed_ids_.push_back(t.id);
    if (!seed_id.empty()) proposal_seeds_[t.id] = seed_id;
    candidates_.push_back(std::move(t));
  }
  const Status ranked = rerank();
  if (!ranked.ok()) {
    candidates_ = before;
    proposed_ids_ = proposed_before;
    proposal_seeds_ = seeds_before;
    rerank();
    return "; proposals not ranked (" + ranked.message + ")";
  }
  if (proposed_ids_.empty()) return "; nothing proposed improves on the top " + std::to_string(seeds.size());
  return "; " + std::to_string(proposed_ids_.size()) + " proposed for the learned preferences";
}

void InteractionSession::proposalSeeds(std::vector<Trajectory>* seeds,
                                       std::vector<std::vector<std::size_t>>* held) const {
  const auto listed = [](const std::vector<std::string>& ids, const std::string& id) {
    return std::find(ids.begin(), ids.end(), id) != ids.end();
  };
  const auto candidate = [this](const std::string& id) -> const Trajectory* {
    for (const Trajectory& t : candidates_) {
      if (t.id == id) return &t;
    }
    return nullptr;
  };
  // Right after a correction: that correction, refined with what the person moved held, and nothing else.
  if (settings_.refine_corrections && to_refine_) {
    if (const Trajectory* t = candidate(to_refine_->id)) {
      seeds->push_back(*t);
      held->push_back(to_refine_->held);
    }
  }
  if (!seeds->empty()) return;
  // Otherwise the best of the robot's own candidates. Not proposals, so proposals never feed on proposals; not the
  // person's corrections (kept ones and this visit's), which are shown as the person made them. Not a seed whose
  // proposal the person passed over: optimised again under the updated weights, it finds what they still like and comes
  // back on top however often the person says it is worse.
  const auto persons = [&](const std::string& id) { return listed(kept_ids_, id) || listed(corrected_ids_, id); };
  for (std::size_t i = 0; i < ranking_.order.size() && static_cast<int>(seeds->size()) < settings_.propose_seeds; ++i) {
    const Trajectory& t = candidates_[ranking_.order[i]];
    if (!listed(proposed_ids_, t.id) && !persons(t.id) && !listed(passed_over_seeds_, t.id)) seeds->push_back(t);
  }
  held->clear();  // none held: the robot's own candidates are free to change
}

std::vector<std::size_t> InteractionSession::movedMost(const Trajectory& better) const {
  const Trajectory& top = *topTrajectory();
  if (better.size() < 3) return {};
  std::vector<double> distance(better.size(), 0.0);
  for (std::size_t i = 1; i + 1 < better.size() && i + 1 < top.size(); ++i) {
    distance[i] = (better.waypoints[i].object.translation() - top.waypoints[i].object.translation()).norm();
  }
  const double farthest = *std::max_element(distance.begin(), distance.end());
  std::vector<std::size_t> held;
  if (!(farthest > 0.0)) return held;
  for (std::size_t i = 1; i + 1 < distance.size(); ++i) {
    if (distance[i] >= kHeldShareOfFarthest * farthest) held.push_back(i);
  }
  return held;
}

std::string InteractionSession::proposalSeed(const std::vector<Trajectory>& seeds, const std::string& proposal_id) {
  for (const Trajectory& seed : seeds) {
    if (proposal_id == seed.id + kProposalIdSuffix) return seed.id;
  }
  return "";
}

void InteractionSession::passOverShownProposal() {
  const auto it = proposal_seeds_.find(topTrajectory()->id);
  if (it != proposal_seeds_.end() &&
      std::find(passed_over_seeds_.begin(), passed_over_seeds_.end(), it->second) == passed_over_seeds_.end()) {
    passed_over_seeds_.push_back(it->second);
  }
}

std::string InteractionSession::addKeptCorrections(const Scene& scene, std::vector<Trajectory>* candidates) {
  Result<std::vector<Trajectory>> kept = services_.keptCorrections(settings_.profile, scene);
  if (!kept.ok()) return " (kept corrections unavailable: " + kept.status().message + ")";
  std::size_t added = 0;
  for (Trajectory& t : kept.value()) {
    if (t.size() != candidates->front().size()) continue;  // made with another waypoint count; cannot be ranked here
    t.id = uniqueId(*candidates, t.id);
    candidates->push_back(std::move(t));
    ++added;
  }
  if (added == 0) return "";
  return " and " + std::to_string(added) + " correction" + (added == 1 ? "" : "s") + " kept from earlier visits";
}

std::string InteractionSession::uniqueId(const std::vector<Trajectory>& candidates, const std::string& base) {
  auto taken = [&](const std::string& id) {
    return std::any_of(candidates.begin(), candidates.end(), [&](const Trajectory& t) { return t.id == id; });
  };
  std::string id = base;
  for (int n = 2; taken(id); ++n) id = base + "_" + std::to_string(n);
  return id;
}

std::vector<const Trajectory*> InteractionSession::top(std::size_t k) const {
  std::vector<const Trajectory*> result;
  for (std::size_t i = 0; i < std::min(k, ranking_.order.size()); ++i)
    result.push_back(&candidates_[ranking_.order[i]]);
  return result;
}

const Trajectory* InteractionSession::topTrajectory() const {
  return ranking_.order.empty() ? nullptr : &candidates_[ranking_.order.front()];
}

Status InteractionSession::rerank() {
  Result<TrajectoryRanking> ranking = services_.rankTrajectories(settings_.profile, *scene_, candidates_);
  if (!ranking.ok()) return ranking.status();
  Status valid = checkRanking(ranking.value(), candidates_.size());
  if (!valid.ok()) return valid;
  ranking_ = std::move(ranking).value();
  page_ = 0;
  ++revision_;
  return Status::success();
}

std::vector<std::size_t> InteractionSession::shownRanks() const {
  std::vector<std::size_t> ranks;
  if (ranking_.order.empty()) return ranks;
  ranks.push_back(1);
  for (std::size_t k = 0; k + 1 < kShownPaths; ++k) {
    const std::size_t rank = pageStart(page_) + k;
    if (rank <= ranking_.order.size()) ranks.push_back(rank);
  }
  return ranks;
}

std::vector<const Trajectory*> InteractionSession::shown() const {
  std::vector<const Trajectory*> result;
  for (std::size_t rank : shownRanks()) result.push_back(&candidates_[ranking_.order[rank - 1]]);
  return result;
}

bool InteractionSession::hasOtherPaths() const { return pageStart(page_ + 1) <= ranking_.order.size(); }

Status InteractionSession::showOtherPaths() {
  if (!hasTask()) return Status::error(StatusCode::kInvalidArgument, "no task loaded");
  if (!hasOtherPaths()) {
    return Status::error(StatusCode::kIndexOutOfRange,
                         "no other paths: all " + std::to_string(ranking_.order.size()) + " candidates were shown");
  }
  ++page_;
  ++revision_;
  const std::vector<std::size_t> ranks = shownRanks();
  return Status::success("showing ranks " + std::to_string(ranks[1]) + ".." + std::to_string(ranks.back()) +
                         " beside the top");
}

Status InteractionSession::prefer(int rank) {
  if (!hasTask()) return Status::error(StatusCode::kInvalidArgument, "no task loaded");
  const std::vector<std::size_t> ranks = shownRanks();
  if (rank < 2 || std::find(ranks.begin() + 1, ranks.end(), static_cast<std::size_t>(rank)) == ranks.end()) {
    std::string shown_list;
    for (std::size_t k = 1; k < ranks.size(); ++k) shown_list += (k > 1 ? ", " : "") + std::to_string(ranks[k]);
    return Status::error(StatusCode::kIndexOutOfRange,
                         "rank " + std::to_string(rank) + " is not a shown lower rank (" + shown_list + ")");
  }
  const Trajectory& shown = candidates_[ranking_.order[0]];
  const Trajectory& better = candidates_[ranking_.order[rank - 1]];
  Result<std::uint64_t> version =
      services_.submitFeedback(settings_.profile, *scene_, shown, better, FeedbackType::kRerank);
  if (!version.ok()) return version.status();
  passOverShownProposal();
  return afterFeedback(version.value(), "re-rank");
}

Result<Correction> InteractionSession::deform(std::vector<WaypointTarget> targets,
                                              std::vector<std::size_t> moved) const {
  const Trajectory& top = *topTrajectory();
  CorrectionRequest request;
  request.targets = std::move(targets);
  // A marker dragged into the table stops at the table: the preview shows how far the waypoint can go.
  request.stop_at_contact = true;
  Result<CorrectionResult> corrected = services_.correctWaypoints(*scene_, top, request);
  if (!corrected.ok()) return corrected.status();
  if (corrected->trajectory.size() != top.size()) {
    return Status::error(StatusCode::kWaypointCountMismatch, "corrected trajectory has " +
                                                                 std::to_string(corrected->trajectory.size()) +
                                                                 " waypoints, expected " + std::to_string(top.size()));
  }
  Correction next;
  next.corrected = std::move(corrected->trajectory);
  next.corrected.scene_id = scene_->id;
  next.targets = std::move(request.targets);
  next.moved = std::move(moved);
  return next;
}

Result<Correction> InteractionSession::withTarget(std::size_t waypoint, const Eigen::Isometry3d& object_pose) {
  if (!hasTask()) return Status::error(StatusCode::kInvalidArgument, "no task loaded");
  const Trajectory& top = *topTrajectory();
  if (waypoint == 0 || waypoint + 1 >= top.size()) {
    return Status::error(StatusCode::kIndexOutOfRange, "waypoint " + std::to_string(waypoint) +
                                                           " is the start, the goal or beyond the " +
                                                           std::to_string(top.size()) + " waypoints");
  }
  if (!isFinite(object_pose)) return Status::error(StatusCode::kNonFinite, "object pose is not finite");
  std::vector<WaypointTarget> targets = correction_ ? correction_->targets : std::vector<WaypointTarget>{};
  std::vector<std::size_t> moved = correction_ ? correction_->moved : std::vector<std::size_t>{};
  const WaypointTarget target = WaypointTarget::toolPose(waypoint, object_pose * scene_->held.grasp.inverse());
  auto same = [&](const WaypointTarget& t) { return t.waypoint == waypoint; };
  const auto existing = std::find_if(targets.begin(), targets.end(), same);
  if (existing != targets.end()) {
    *existing = target;
  } else {
    targets.push_back(target);
    moved.push_back(waypoint);
  }
  return deform(std::move(targets), std::move(moved));
}

Status InteractionSession::correctWaypoint(std::size_t waypoint, const Eigen::Isometry3d& object_pose) {
  Result<Correction> next = withTarget(waypoint, object_pose);
  if (!next.ok()) return next.status();
  correction_ = std::move(next).value();
  correction_->corrected.id = topTrajectory()->id + "_corrected_" + std::to_string(++correction_serial_);
  preview_.reset();
  ++revision_;
  return Status::success("waypoint " + std::to_string(waypoint) + " corrected (" +
                         std::to_string(correction_->moved.size()) + " moved so far)");
}

Status InteractionSession::previewWaypoint(std::size_t waypoint, const Eigen::Isometry3d& object_pose) {
  Result<Correction> next = withTarget(waypoint, object_pose);
  if (!next.ok()) return next.status();
  preview_ = std::move(next).value();
  preview_->corrected.id = topTrajectory()->id + "_preview";
  ++revision_;
  return Status::success("waypoint " + std::to_string(waypoint) + " previewed");
}

Status InteractionSession::submitCorrection() {
  if (!hasTask()) return Status::error(StatusCode::kInvalidArgument, "no task loaded");
  if (!correction_) return Status::error(StatusCode::kInvalidArgument, "no correction pending");
  // The learner keeps the correction under its id: unique among the candidates, which hold the kept ones too.
  correction_->corrected.id = uniqueId(candidates_, correction_->corrected.id);
  Result<std::uint64_t> version = services_.submitFeedback(settings_.profile, *scene_, *topTrajectory(),
                                                           correction_->corrected, FeedbackType::kInteractive);
  if (!version.ok()) return version.status();
  passOverShownProposal();
  corrected_ids_.push_back(correction_->corrected.id);
  to_refine_ = Refinement{correction_->corrected.id, correction_->moved};
  candidates_.push_back(correction_->corrected);
  return afterFeedback(version.value(), "interactive");
}

Status InteractionSession::afterFeedback(std::uint64_t version, const std::string& kind) {
  ++feedback_count_;
  correction_.reset();
  preview_.reset();
  ++revision_;
  Status ranked = rerank();
  if (!ranked.ok()) {
    to_refine_.reset();  // no proposal round follows this correction, and the next feedback is not right after it
    return Status::error(ranked.code, "feedback accepted (version " + std::to_string(version) +
                                          ") but the re-rank failed: " + ranked.message);
  }
  return Status::success(kind + " feedback accepted, weight version " + std::to_string(version) + proposeAndRerank());
}

Status InteractionSession::addExternalCorrection(Trajectory better) {
  if (!hasTask()) return Status::error(StatusCode::kInvalidArgument, "no task loaded");
  if (better.scene_id != scene_->id) {
    return Status::error(StatusCode::kSceneMismatch,
                         "trajectory.scene_id '" + better.scene_id + "' is not the task '" + scene_->id + "'");
  }
  if (!candidates_.empty() && better.size() != candidates_.front().size()) {
    return Status::error(StatusCode::kWaypointCountMismatch,
                         "the corrected trajectory has " + std::to_string(better.size()) + " waypoints");
  }
  passOverShownProposal();  // the push was on the top shown
  better.id = uniqueId(candidates_, better.id);
  corrected_ids_.push_back(better.id);
  to_refine_ = Refinement{better.id, movedMost(better)};
  ++feedback_count_;
  candidates_.push_back(std::move(better));
  correction_.reset();
  preview_.reset();
  ++revision_;
  const std::string id = candidates_.back().id;
  Status ranked = rerank();
  if (!ranked.ok()) {
    to_refine_.reset();
    return ranked;
  }
  return Status::success("external correction " + id + " added" + proposeAndRerank());
}

bool InteractionSession::discardCorrection() {
  if (!correction_) return false;
  correction_.reset();
  preview_.reset();
  ++revision_;
  return true;
}

}  // namespace markers
}  // namespace coactive
