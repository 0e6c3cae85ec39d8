#include "coactive_sim/rankers.h"

#include <algorithm>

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

}  // namespace

RankerRegistry RankerRegistry::standard() {
  RankerRegistry r;
  r.names_ = {"tpp"};
  for (const Ablation& a : kAblations) r.names_.push_back(a.name);
  return r;
}

bool RankerRegistry::has(const std::string& name) const {
  return std::find(names_.begin(), names_.end(), name) != names_.end();
}

std::unique_ptr<Ranker> RankerRegistry::make(const std::string& name) const {
  if (!has(name)) return nullptr;
  if (name == "tpp") return std::make_unique<TppRanker>();
  for (const Ablation& a : kAblations) {
    if (name == a.name) return std::make_unique<TppRanker>(FeatureGroupMask::only(a.group));
  }
  return nullptr;
}

std::unique_ptr<Ranker> RankerRegistry::trainOracle(const std::vector<const CandidateSet*>& /*training*/,
                                                    const std::vector<const std::vector<double>*>& /*labels*/) const {
  return nullptr;
}

bool RankerRegistry::hasOracle() const { return false; }

std::vector<std::string> RankerRegistry::missing() const {
  return {"geometric: no Geometric ranker in coactive_learner yet", "manual: no Manual ranker in coactive_learner yet",
          "mmp_online: no MMP-online ranker in coactive_learner yet",
          "oracle_svm: no Oracle-SVM ranker in coactive_learner yet"};
}

}  // namespace sim
}  // namespace coactive
