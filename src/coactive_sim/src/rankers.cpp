#include "coactive_sim/rankers.h"

#include <cstdio>
#include <cstdlib>

#include "coactive_learner/baselines.h"
#include "coactive_learner/svm_rankers.h"
#include "coactive_learner/tpp.h"

namespace coactive {
namespace sim {
namespace {

struct Ablation {
  const char* name;
  FeatureGroup group;
};
constexpr Ablation kAblations[] = {{"tpp_object_object", FeatureGroup::kObjectObject},
                                   {"tpp_robot", FeatureGroup::kRobot},
                                   {"tpp_object", FeatureGroup::kObject},
                                   {"tpp_object_env", FeatureGroup::kObjectEnv}};
constexpr char kMmpPrefix[] = "mmp_online@";

}  // namespace

void FixedScoreRanker::score(const CandidateSet& candidates, Eigen::VectorXd* scores) const {
  const Eigen::Index n = static_cast<Eigen::Index>(candidates.size());
  *scores = scores_.size() == n ? scores_ : Eigen::VectorXd::Zero(n);
}

RankerRegistry RankerRegistry::standard() { return RankerRegistry(); }

std::string RankerRegistry::mmpName(double c) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%s%g", kMmpPrefix, c);
  return buffer;
}

bool RankerRegistry::has(const std::string& name) const { return make(name) != nullptr; }

std::unique_ptr<Ranker> RankerRegistry::make(const std::string& name) const {
  if (name == "tpp") return std::make_unique<TppRanker>();
  for (const Ablation& a : kAblations) {
    if (name == a.name) return std::make_unique<TppRanker>(FeatureGroupMask::only(a.group));
  }
  // The sampler's generation order starts with via-pose plans that keep the object upright (a hand-coded
  // preference, not geometric planning), so the task-independent Geometric baseline is the shortest path.
  if (name == "geometric") return std::make_unique<GeometricRanker>(GeometricRanker::Order::kShortestObjectPath);
  if (name == "geometric_generation") return std::make_unique<GeometricRanker>(GeometricRanker::Order::kGeneration);
  if (name == "manual") return std::make_unique<ManualRanker>();
  if (name.rfind(kMmpPrefix, 0) == 0) {
    const std::string value = name.substr(sizeof(kMmpPrefix) - 1);
    char* end = nullptr;
    SvmSettings settings;
    settings.c = std::strtod(value.c_str(), &end);
    if (value.empty() || end == nullptr || *end != '\0' || !settings.validate().ok()) return nullptr;
    return std::make_unique<MmpOnlineRanker>(settings);
  }
  return nullptr;
}

std::unique_ptr<Ranker> RankerRegistry::trainOracle(const std::vector<const CandidateSet*>& training,
                                                    const std::vector<const std::vector<double>*>& labels) const {
  Result<std::unique_ptr<OracleSvmRanker>> oracle = OracleSvmRanker::train(training, labels);
  if (!oracle.ok()) return nullptr;
  return std::move(oracle).value();
}

}  // namespace sim
}  // namespace coactive
