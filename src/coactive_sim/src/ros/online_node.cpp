#include "coactive_sim/online_node.h"

#include <ros/package.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "coactive_core/scene_yaml.h"
#include "coactive_planner/robot_model.h"
#include "coactive_sim/online.h"
#include "coactive_sim/task_suite.h"

namespace coactive {
namespace sim {
namespace {

constexpr char kLogger[] = "coactive.sim.eval_online";

bool readInt(ros::NodeHandle& pnh, const std::string& key, int lo, int hi, int* value) {
  if (!pnh.hasParam(key)) return true;
  int v = 0;
  if (!pnh.getParam(key, v) || v < lo || v > hi) {
    ROS_ERROR_STREAM_NAMED(kLogger, "~" << key << " must be an integer in " << lo << ".." << hi);
    return false;
  }
  *value = v;
  return true;
}

bool readString(ros::NodeHandle& pnh, const std::string& key, std::string* value) {
  if (!pnh.hasParam(key)) return true;
  if (!pnh.getParam(key, *value)) {
    ROS_ERROR_STREAM_NAMED(kLogger, "~" << key << " must be a string");
    return false;
  }
  return true;
}

}  // namespace

int runOnlineNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  std::string repo = (std::filesystem::path(ros::package::getPath("coactive_sim")) / ".." / "..").string();
  std::string tasks = "grocery/g04_cup_checkout_a";
  std::string profile = "eval_online";
  std::string out;
  int seeds = 2, rounds = 20, count = 0;
  if (!readString(pnh, "repo", &repo) || !readString(pnh, "tasks", &tasks) || !readString(pnh, "profile", &profile) ||
      !readString(pnh, "out", &out) || !readInt(pnh, "seeds", 1, 100, &seeds) ||
      !readInt(pnh, "rounds", 1, 100, &rounds) || !readInt(pnh, "count", 0, 1000, &count)) {
    return 2;
  }
  Result<std::map<std::string, RobotSpec>> specs = loadRobotSpecs(repo + "/src/coactive_sim/config/robots.yaml", repo);
  if (!specs.ok()) {
    ROS_ERROR_STREAM_NAMED(kLogger, specs.status().toString());
    return 2;
  }
  EvalSettings settings;
  settings.rounds = rounds;
  settings.seeds.clear();
  for (int s = 1; s <= seeds; ++s) settings.seeds.push_back(static_cast<std::uint32_t>(s));

  std::vector<CurveRow> rows;
  std::string item;
  for (std::stringstream list(tasks); std::getline(list, item, ',');) {
    const std::string path = repo + "/tasks/" + item + ".yaml";
    Result<Scene> scene = loadSceneFile(path);
    if (!scene.ok()) {
      ROS_ERROR_STREAM_NAMED(kLogger, scene.status().toString());
      return 2;
    }
    if (!specs->count(scene->robot)) {
      ROS_ERROR_STREAM_NAMED(kLogger, path << ": robot '" << scene->robot << "' is not in config/robots.yaml");
      return 2;
    }
    const RobotSpec& robot = specs->at(scene->robot);
    Result<RobotModelOptions> options = robot.modelOptions();
    Result<RobotModel> model =
        options.ok() ? RobotModel::fromUrdfFile(robot.urdf, robot.base_link, robot.tip_link, options.value())
                     : Result<RobotModel>(options.status());
    if (!model.ok()) {
      ROS_ERROR_STREAM_NAMED(kLogger, model.status().toString());
      return 2;
    }
    CandidateSpec spec = defaultCandidateSpec(item.substr(0, item.find('/')));
    if (count > 0) spec.count = count;
    Result<std::vector<CurveRow>> task_rows =
        runOnline(nh, ServiceNames{}, {path}, spec, jointLimitTable(model.value()), settings, profile);
    if (!task_rows.ok()) {
      ROS_ERROR_STREAM_NAMED(kLogger, item << ": " << task_rows.status().toString());
      return 1;
    }
    double first = 0.0, last = 0.0;
    for (const CurveRow& r : task_rows.value()) {
      if (r.round == 0) first += r.ndcg1 / seeds;
      if (r.round == rounds) last += r.ndcg1 / seeds;
    }
    ROS_INFO_STREAM_NAMED(kLogger, item << ": TPP through learner_node, nDCG@1 " << first << " -> " << last << " after "
                                        << rounds << " feedbacks (" << seeds << " seeds, " << spec.count
                                        << " candidates)");
    rows.insert(rows.end(), task_rows->begin(), task_rows->end());
  }
  if (!out.empty()) {
    std::ofstream f(out, std::ios::trunc);
    f << "experiment,setting,ranker,feedback,task,category,seed,round,ndcg1,ndcg3,regret\n";
    for (const CurveRow& r : rows) {
      f << r.experiment << "," << r.setting << "," << r.ranker << "," << r.feedback << "," << r.task << ","
        << r.category << "," << r.seed << "," << r.round << "," << r.ndcg1 << "," << r.ndcg3 << "," << r.regret << "\n";
    }
    if (!f) {
      ROS_ERROR_STREAM_NAMED(kLogger, "cannot write " << out);
      return 1;
    }
  }
  return 0;
}

}  // namespace sim
}  // namespace coactive
