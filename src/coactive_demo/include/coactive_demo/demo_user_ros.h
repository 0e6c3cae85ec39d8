#pragma once
// The demo's simulated person on the real interfaces: reads ~display_state of the marker server (what a person sees
// in Rviz), decides with DemoUser, and acts exactly as a person would: InteractiveMarkerFeedback on the server's
// feedback topic as Rviz publishes it (MENU_SELECT on a path or the task menu; MOUSE_DOWN, POSE_UPDATEs, MOUSE_UP on
// a waypoint marker), and on the simulated Baxter the grasp topic plus a guiding wrench at the wrist. It walks
// through every task until satisfied (or out of patience), writes progress.csv and summary.md, then returns.
//
// Threading: run() executes the script on the calling thread; an AsyncSpinner(1) started by run() delivers the
// subscriptions, whose callbacks only store the latest message under a mutex.

#include <coactive_msgs/DisplayState.h>
#include <coactive_msgs/ExecutionState.h>
#include <ros/ros.h>
#include <visualization_msgs/InteractiveMarkerFeedback.h>

#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "coactive_demo/demo_user.h"
#include "coactive_ros/service_client.h"

namespace coactive {
namespace demo {

struct DemoUserRosSettings {
  DemoUserSettings user;
  enum class Correction { kZeroG, kInteractive } correction = Correction::kZeroG;
  /// zero-G: the robot interface the marker server drives (executor_node), whose ~state tells phases and corrections
  std::string robot_namespace = "coactive_executor";
  /// zero-G: the simulated Baxter, whose ~grasp and ~wrist_wrench the person's hand acts on (empty: robot_namespace)
  std::string hand_namespace = "baxter_sim";
  std::string results_dir;  ///< progress.csv, summary.md, stills; empty: write nothing
  /// A program and its arguments (space-separated, run without a shell) taking a still; "{file}" in an argument is
  /// the PNG path. Empty: no stills.
  std::string screenshot_command;
  double step_timeout = 60.0;  ///< s to wait for the interface to react to one action
  /// "show other paths" the person asks for per ranking when no shown path looks better, before correcting
  int browse_pages = 3;
  std::string title = "coactive demo";  ///< heading of summary.md
};

/// Reads the private parameter ~protocol ("paper" or "jnd", coactive_sim's user protocols) into `protocol`, which
/// keeps its value when the parameter is not set.
Status readUserProtocol(const ros::NodeHandle& private_nh, sim::UserProtocol* protocol);

/// Reads the private parameters (profile, protocol, seed, max_feedbacks, browse_pages, browse_before_correcting,
/// correction,
/// robot_namespace, hand_namespace, results_dir, screenshot_command, step_timeout, title, base_link/tip_link for the
/// joint-limit table).
Result<DemoUserRosSettings> loadDemoUserSettings(const ros::NodeHandle& private_nh);

/// The arm's joint limits for s* (robot_description with ~base_link / ~tip_link); empty, with a warning, when they
/// are not given or do not load.
sim::JointLimitTable jointLimitsFromParams(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh);

class DemoUserRos {
 public:
  DemoUserRos(ros::NodeHandle nh, DemoUserRosSettings settings, DemoUser user);
  /// Runs every task; OK when all tasks were worked through and the outputs were written.
  Status run();

 private:
  struct Step {
    std::uint32_t task = 0;
    std::string task_id;
    int feedbacks = 0;
    std::string action;
    RankingQuality quality;
    std::uint64_t weight_version = 0;
    double seconds = 0.0;
  };
  struct TaskSummary {
    std::string task_id;
    int rerank = 0, zero_g = 0, interactive = 0, failed = 0;
    bool satisfied = false;
    RankingQuality first, last;
    std::string end_reason;
    bool revisit = false;          ///< the task was worked on earlier in this run
    std::size_t kept = 0;          ///< corrections kept from earlier visits among the candidates at the start
    bool kept_on_top = false;      ///< ... and one of them was the top at the start
    bool proposed_on_top = false;  ///< the top at the start was a proposal for the learned preferences
  };

  /// The summary of a task just shown (first ranking judged, revisit and kept corrections noted); prints it.
  TaskSummary beginTask(const coactive_msgs::DisplayState& d, const Scene& scene, const std::vector<Trajectory>& ranked,
                        const std::vector<TaskSummary>& earlier);
  /// Carries out a prefer or correct decision through the interface; `kind` describes it for the progress line.
  Status act(const Decision& decision, const Scene& scene, const std::vector<Trajectory>& ranked, TaskSummary* task,
             std::string* kind);

  void onDisplayState(const coactive_msgs::DisplayStateConstPtr& msg);
  void onRobotState(const coactive_msgs::ExecutionStateConstPtr& msg);
  coactive_msgs::DisplayStateConstPtr display() const;
  coactive_msgs::ExecutionStateConstPtr robot() const;
  /// Polls until `done` holds for the latest display (and robot) state or the step timeout passes.
  bool waitFor(const std::function<bool()>& done, double timeout);

  void sendMenu(const std::string& marker, std::uint32_t entry);
  void sendPose(const std::string& marker, std::uint8_t event, const geometry_msgs::Pose& pose);
  Status prefer(int rank);
  /// "show other paths" on path_rank_1; counts the page.
  Status showOthers();
  /// Whether the person may ask for other paths now (the display has more; fewer than browse_pages asked for on this
  /// ranking; the count restarts with every feedback and task).
  bool mayShowOthers(const coactive_msgs::DisplayState& d);
  Status nextTask();
  Status correctInteractive(const Decision& decision);
  Status correctZeroG(const Decision& decision);
  void screenshot(const std::string& name);
  Status writeOutputs(const std::vector<TaskSummary>& tasks, double seconds);

  ros::NodeHandle nh_;
  DemoUserRosSettings settings_;
  DemoUser user_;
  RosServices services_;  ///< the planner's correct_waypoint (a zero-G push's target, seen before pushing)
  ros::Subscriber display_sub_, robot_sub_;
  ros::Publisher feedback_pub_, grasp_pub_, wrench_pub_;
  mutable std::mutex mutex_;
  coactive_msgs::DisplayStateConstPtr display_;
  coactive_msgs::ExecutionStateConstPtr robot_;
  std::vector<Step> steps_;
  std::string paged_task_;
  std::uint32_t paged_feedbacks_ = 0;
  int pages_ = 0;
  std::vector<std::string> stills_;
  ros::WallTime start_;
};

}  // namespace demo
}  // namespace coactive
