#include "coactive_sim/rankers.h"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "coactive_learner/baselines.h"
#include "coactive_learner/svm_rankers.h"
#include "coactive_learner/tpp.h"
#include "coactive_learner/tpp_variants.h"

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

Result<Eigen::VectorXd> loadFeatureScales(const std::string& path) {
  try {
    const YAML::Node root = YAML::LoadFile(path);
    const YAML::Node list = root["feature_scales"];
    if (!list || !list.IsSequence()) {
      return Status::error(StatusCode::kInvalidArgument, path + ": no `feature_scales` list");
    }
    Eigen::VectorXd scales(static_cast<Eigen::Index>(list.size()));
    for (std::size_t i = 0; i < list.size(); ++i) scales[static_cast<Eigen::Index>(i)] = list[i].as<double>();
    const Status valid = validateFeatureScales(scales);
    if (!valid.ok()) return Status::error(valid.code, path + ": " + valid.message);
    return scales;
  } catch (const YAML::Exception& e) {
    return Status::error(StatusCode::kInvalidArgument, path + ": " + e.what());
  }
}

Status writeFeatureScales(const std::string& path, const Eigen::VectorXd& scales, const std::string& provenance) {
  if (Status valid = validateFeatureScales(scales); !valid.ok()) return valid;
  std::ofstream out(path, std::ios::trunc);
  out << "# Fixed feature scales of the tpp_scaled learner (coactive_learner/tpp_variants.h), loaded by\n"
      << "# learner_node as ~feature_scales. " << provenance << "\n"
      << "# Per feature, the standard deviation over the pooled candidates; 0: constant there, never learned.\n"
      << "feature_scales: [";
  char buffer[32];
  for (Eigen::Index i = 0; i < scales.size(); ++i) {
    std::snprintf(buffer, sizeof(buffer), "%.17g", scales[i]);
    out << (i == 0 ? "" : ",") << (i % 6 == 0 ? "\n  " : " ") << buffer;
  }
  out << "]\n";
  out.close();
  return out.good() ? Status::success() : Status::error(StatusCode::kStoreError, "cannot write " + path);
}

Status RankerRegistry::setFeatureScales(const Eigen::VectorXd& scales) {
  const Status valid = validateFeatureScales(scales);
  if (valid.ok()) feature_scales_ = scales;
  return valid;
}

bool RankerRegistry::has(const std::string& name) const { return make(name) != nullptr; }

std::unique_ptr<Ranker> RankerRegistry::make(const std::string& name) const {
  if (name == "tpp") return std::make_unique<TppRanker>();
  if (name == "tpp_standardised") return std::make_unique<StandardisedTppRanker>();
  if (name == "tpp_scaled") {
    if (feature_scales_.size() == 0) return nullptr;
    return std::make_unique<ScaledTppRanker>(feature_scales_);
  }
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
