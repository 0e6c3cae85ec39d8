// user_study_node: the simulated user study online (coactive_demo/user_study.h) through planner_node, learner_node
// and proposer_node. Writes ~results_dir/study.csv and summary.md, then exits (0 on success).
//
// Parameters (private): task_files (space-separated scene files), profiles (space-separated coactive_sim profiles;
// empty: all), learner_suffix (e.g. "@baxter"), seed, max_feedbacks, num_candidates, propose_seeds, refine_corrections,
// browse_pages, browse_before_correcting, correction (zero_g | interactive), judgement_noise, results_dir, title,
// service_timeout (s), base_link / tip_link (the chain whose joint limits s* judges, with the global robot_description
// and robot_config).
#include <ros/ros.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "coactive_core/scene_yaml.h"
#include "coactive_demo/demo_user_ros.h"
#include "coactive_demo/user_study.h"
#include "coactive_ros/ros_params.h"
#include "coactive_ros/service_client.h"

namespace {

using namespace coactive;

constexpr char kLogger[] = "coactive.demo.user_study";

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

Status loadSettings(const ros::NodeHandle& nh, demo::UserStudySettings* s, std::vector<std::string>* task_files,
                    std::string* results_dir, std::string* title, double* timeout) {
  std::string tasks, profiles, correction = "zero_g";
  int seed = static_cast<int>(s->seed), count = static_cast<int>(s->sampling.count);
  for (const Status& status : {
           ros_params::readRequiredString(nh, "task_files", &tasks),
           ros_params::readString(nh, "profiles", &profiles),
           ros_params::readString(nh, "learner_suffix", &s->learner_suffix),
           ros_params::readInt(nh, "seed", 0, 1 << 30, &seed),
           ros_params::readInt(nh, "max_feedbacks", 1, 100, &s->max_feedbacks),
           ros_params::readInt(nh, "num_candidates", 2, 200, &count),
           ros_params::readInt(nh, "propose_seeds", 0, 10, &s->propose_seeds),
           ros_params::readBool(nh, "refine_corrections", &s->refine_corrections),
           ros_params::readInt(nh, "browse_pages", 0, 100, &s->browse_pages),
           ros_params::readBool(nh, "browse_before_correcting", &s->browse_before_correcting),
           demo::readUserProtocol(nh, &s->protocol),
           ros_params::readDouble(nh, "judgement_noise", 0.0, 10.0, &s->judgement_noise),
           ros_params::readString(nh, "correction", &correction),
           ros_params::readRequiredString(nh, "results_dir", results_dir),
           ros_params::readString(nh, "title", title),
           ros_params::readDouble(nh, "service_timeout", 1.0, 600.0, timeout),
       }) {
    if (!status.ok()) return status;
  }
  s->seed = static_cast<std::uint32_t>(seed);
  s->sampling.seed = s->seed;
  s->sampling.count = static_cast<std::uint32_t>(count);
  s->profiles = words(profiles);
  *task_files = words(tasks);
  if (correction == "zero_g") {
    s->correction = demo::UserStudySettings::Correction::kZeroG;
  } else if (correction == "interactive") {
    s->correction = demo::UserStudySettings::Correction::kInteractive;
  } else {
    return ros_params::badParam(nh, "correction", "'" + correction + "' is not zero_g or interactive");
  }
  return s->validate();
}

Status run(ros::NodeHandle& nh, ros::NodeHandle& private_nh) {
  demo::UserStudySettings settings;
  std::vector<std::string> task_files;
  std::string results_dir, title = "coactive: simulated user study through the nodes";
  double timeout = 60.0;
  if (Status s = loadSettings(private_nh, &settings, &task_files, &results_dir, &title, &timeout); !s.ok()) return s;
  std::vector<Scene> tasks;
  for (const std::string& file : task_files) {
    Result<Scene> scene = loadSceneFile(file);
    if (!scene.ok()) return Status::error(scene.status().code, file + ": " + scene.status().message);
    tasks.push_back(std::move(scene).value());
  }
  RosServices services(nh);
  if (Status s = services.waitForServices(timeout); !s.ok()) return s;
  const sim::JointLimitTable limits = demo::jointLimitsFromParams(nh, private_nh);
  const auto start = std::chrono::steady_clock::now();
  const auto progress = [](const demo::StudyTaskRow& r) {
    std::printf(
        "study %s %2d %-32s %s after %d re-rank + %d corrections (%d refused), label %d -> %d, top %s (%s), "
        "%.1f s\n",
        r.profile.c_str(), r.order + 1, r.task.c_str(), r.satisfied ? "satisfied" : "gave up", r.rerank, r.corrections,
        r.failed, r.first_label, r.last_label, r.final_top.c_str(), r.final_origin.c_str(), r.seconds);
    std::fflush(stdout);
  };
  Result<std::vector<demo::StudyTaskRow>> rows = demo::runUserStudy(services, tasks, settings, limits, progress);
  if (!rows.ok()) return rows.status();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::error_code error;
  std::filesystem::create_directories(results_dir, error);
  if (error) return Status::error(StatusCode::kInternalError, "cannot create " + results_dir + ": " + error.message());
  return demo::writeUserStudy(results_dir, title, settings, rows.value(), seconds);
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "user_study");
  ros::NodeHandle nh, private_nh("~");
  const Status status = run(nh, private_nh);
  if (!status.ok()) ROS_FATAL_NAMED(kLogger, "%s", status.toString().c_str());
  return status.ok() ? 0 : 1;
}
