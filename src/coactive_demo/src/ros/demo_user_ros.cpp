#include "coactive_demo/demo_user_ros.h"

#include <geometry_msgs/WrenchStamped.h>
#include <spawn.h>
#include <std_msgs/Bool.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <optional>
#include <sstream>

#include "coactive_markers/display.h"
#include "coactive_planner/planner_server.h"
#include "coactive_planner/robot_model.h"
#include "coactive_ros/conversions.h"
#include "coactive_ros/names.h"
#include "coactive_ros/ros_params.h"

namespace coactive {
namespace demo {
namespace {

// The marker protocol of coactive_markers (display.h): marker names and menu entries, as Rviz sends them.
using markers::kCorrectedPathMarker;
using markers::kExecuteEntry;
using markers::kNextTaskEntry;
using markers::kPreferEntry;
using markers::kShowOthersEntry;
using markers::kSubmitCorrectionEntry;
using markers::kTaskMenuMarker;
using markers::pathMarkerName;
using markers::waypointMarkerName;

constexpr char kLogger[] = "coactive.demo.user";
using visualization_msgs::InteractiveMarkerFeedback;
using State = coactive_msgs::ExecutionState;

std::string fixed(double value, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

/// The trajectories of `list` (display.ranked or display.top, named `field` in errors).
std::vector<Trajectory> trajectoriesFrom(const std::vector<coactive_msgs::Trajectory>& list, const char* field,
                                         Status* status) {
  std::vector<Trajectory> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    Result<Trajectory> t = conversions::trajectoryFromMsg(list[i]);
    if (!t.ok()) {
      *status = Status::error(t.status().code,
                              std::string("display ") + field + "[" + std::to_string(i) + "]: " + t.status().message);
      return {};
    }
    out.push_back(std::move(t).value());
  }
  *status = out.empty() ? Status::error(StatusCode::kInvalidArgument, "the display shows no trajectories")
                        : Status::success();
  return out;
}

/// "penalty cost" of the penalty that costs `t` most under `expert` ("no penalty" when none does).
std::string worstPenalty(const sim::SimulatedExpert& expert, const Scene& scene, const Trajectory& t) {
  const sim::PenaltyBreakdown b = expert.evaluate(scene, t);
  int worst = -1;
  double cost = 0.0;
  for (int i = 0; i < sim::kNumPenalties; ++i) {
    if (b.cost(i) > cost) {
      cost = b.cost(i);
      worst = i;
    }
  }
  if (worst < 0) return "no penalty";
  std::ostringstream out;
  out << sim::penaltyName(static_cast<sim::Penalty>(worst)) << ' ' << std::fixed << std::setprecision(2) << cost;
  return out.str();
}

std::vector<Trajectory> rankedFrom(const coactive_msgs::DisplayState& display, Status* status) {
  return trajectoriesFrom(display.ranked, "ranked", status);
}

}  // namespace

Status readUserProtocol(const ros::NodeHandle& nh, sim::UserProtocol* protocol) {
  std::string name = sim::protocolName(*protocol);
  if (Status s = ros_params::readString(nh, "protocol", &name); !s.ok()) return s;
  const std::optional<sim::UserProtocol> parsed = sim::protocolFromName(name);
  if (!parsed) return ros_params::badParam(nh, "protocol", "'" + name + "' is not paper or jnd");
  *protocol = *parsed;
  return Status::success();
}

Result<DemoUserRosSettings> loadDemoUserSettings(const ros::NodeHandle& nh) {
  DemoUserRosSettings s;
  int seed = static_cast<int>(s.user.seed);
  std::string correction = "zero_g";
  for (const Status& status : {
           ros_params::readString(nh, "profile", &s.user.profile),
           readUserProtocol(nh, &s.user.protocol),
           ros_params::readInt(nh, "seed", 0, 1 << 30, &seed),
           ros_params::readInt(nh, "max_feedbacks", 1, 100, &s.user.max_feedbacks_per_task),
           ros_params::readInt(nh, "browse_pages", 0, 100, &s.browse_pages),
           ros_params::readBool(nh, "browse_before_correcting", &s.user.browse_before_correcting),
           ros_params::readDouble(nh, "judgement_noise", 0.0, 10.0, &s.user.judgement_noise),
           ros_params::readString(nh, "correction", &correction),
           ros_params::readString(nh, "robot_namespace", &s.robot_namespace),
           ros_params::readString(nh, "hand_namespace", &s.hand_namespace),
           ros_params::readString(nh, "results_dir", &s.results_dir),
           ros_params::readString(nh, "screenshot_command", &s.screenshot_command),
           ros_params::readDouble(nh, "step_timeout", 1.0, 3600.0, &s.step_timeout),
           ros_params::readString(nh, "title", &s.title),
       }) {
    if (!status.ok()) return status;
  }
  s.user.seed = static_cast<std::uint32_t>(seed);
  if (correction == "zero_g") {
    s.correction = DemoUserRosSettings::Correction::kZeroG;
  } else if (correction == "interactive") {
    s.correction = DemoUserRosSettings::Correction::kInteractive;
  } else {
    return ros_params::badParam(nh, "correction", "'" + correction + "' is not zero_g or interactive");
  }
  if (s.correction == DemoUserRosSettings::Correction::kZeroG && s.robot_namespace.empty()) {
    return ros_params::badParam(nh, "robot_namespace", "zero_g corrections need the robot's namespace");
  }
  return s;
}

sim::JointLimitTable jointLimitsFromParams(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh) {
  std::string urdf, base, tip;
  if (!nh.getParam("robot_description", urdf) || !private_nh.getParam("base_link", base) ||
      !private_nh.getParam("tip_link", tip)) {
    ROS_WARN_NAMED(kLogger, "no robot_description / ~base_link / ~tip_link: s* ignores joint limits");
    return {};
  }
  RobotModelOptions options;  // the robot config the planner reads (velocity limit overrides reach s* too)
  if (Status config = readRobotConfig(nh, &options); !config.ok()) {
    ROS_WARN_NAMED(kLogger, "%s; s* ignores joint limits", config.toString().c_str());
    return {};
  }
  Result<RobotModel> model = RobotModel::fromUrdf(urdf, base, tip, options);
  if (!model.ok()) {
    ROS_WARN_NAMED(kLogger, "robot model: %s; s* ignores joint limits", model.status().toString().c_str());
    return {};
  }
  return sim::jointLimitTable(model.value());
}

DemoUserRos::DemoUserRos(ros::NodeHandle nh, DemoUserRosSettings settings, DemoUser user)
    : nh_(nh), settings_(std::move(settings)), user_(std::move(user)), services_(nh) {
  const std::string server = marker_names::kNodeName;
  display_sub_ = nh_.subscribe(server + "/" + marker_names::kDisplayStateTopic, 5, &DemoUserRos::onDisplayState, this);
  feedback_pub_ = nh_.advertise<InteractiveMarkerFeedback>(
      std::string(marker_names::kServerTopicNamespace) + marker_names::kFeedbackTopicSuffix, 100);
  if (settings_.correction == DemoUserRosSettings::Correction::kZeroG) {
    const std::string& ns = settings_.robot_namespace;
    const std::string& hand = settings_.hand_namespace.empty() ? ns : settings_.hand_namespace;
    robot_sub_ = nh_.subscribe(ns + "/" + robot_names::kStateTopic, 50, &DemoUserRos::onRobotState, this);
    grasp_pub_ = nh_.advertise<std_msgs::Bool>(hand + "/grasp", 10);
    wrench_pub_ = nh_.advertise<geometry_msgs::WrenchStamped>(hand + "/wrist_wrench", 10);
  }
}

void DemoUserRos::onDisplayState(const coactive_msgs::DisplayStateConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  display_ = msg;
}

void DemoUserRos::onRobotState(const coactive_msgs::ExecutionStateConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  robot_ = msg;
}

coactive_msgs::DisplayStateConstPtr DemoUserRos::display() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return display_;
}

coactive_msgs::ExecutionStateConstPtr DemoUserRos::robot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return robot_;
}

bool DemoUserRos::waitFor(const std::function<bool()>& done, double timeout) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    if (done()) return true;
    ros::WallDuration(0.02).sleep();
  }
  return done();
}

void DemoUserRos::sendMenu(const std::string& marker, std::uint32_t entry) {
  InteractiveMarkerFeedback f;
  const auto d = display();
  f.header.frame_id = d ? d->scene.header.frame_id : "";
  f.client_id = ros::this_node::getName() + "/InteractiveMarkers";
  f.marker_name = marker;
  f.control_name = "menu";
  f.event_type = InteractiveMarkerFeedback::MENU_SELECT;
  f.menu_entry_id = entry;
  f.pose.orientation.w = 1.0;
  feedback_pub_.publish(f);
}

void DemoUserRos::sendPose(const std::string& marker, std::uint8_t event, const geometry_msgs::Pose& pose) {
  InteractiveMarkerFeedback f;
  const auto d = display();
  f.header.frame_id = d ? d->scene.header.frame_id : "";
  f.client_id = ros::this_node::getName() + "/InteractiveMarkers";
  f.marker_name = marker;
  f.control_name = "drag";
  f.event_type = event;
  f.pose = pose;
  feedback_pub_.publish(f);
}

Status DemoUserRos::prefer(int rank) {
  const auto before = display();
  sendMenu(pathMarkerName(rank), kPreferEntry);
  const bool reacted = waitFor(
      [&] {
        const auto d = display();
        return d->feedback_messages > before->feedback_messages;
      },
      settings_.step_timeout);
  if (!reacted) return Status::error(StatusCode::kInternalError, "the marker server did not react to the click");
  const auto after = display();
  if (after->feedback_count <= before->feedback_count) return conversions::fromMsg(after->last_status);
  return Status::success("re-rank feedback on rank " + std::to_string(rank));
}

Status DemoUserRos::showOthers() {
  const auto before = display();
  sendMenu(pathMarkerName(1), kShowOthersEntry);
  const bool reacted =
      waitFor([&] { return display()->feedback_messages > before->feedback_messages; }, settings_.step_timeout);
  if (!reacted) return Status::error(StatusCode::kInternalError, "the marker server did not react to the menu");
  const auto after = display();
  if (after->last_status.code != 0) return conversions::fromMsg(after->last_status);
  ++pages_;
  std::string ranks;
  for (std::size_t k = 1; k < after->shown_ranks.size(); ++k) ranks += " " + std::to_string(after->shown_ranks[k]);
  return Status::success("ranks" + ranks + " shown beside the top");
}

bool DemoUserRos::mayShowOthers(const coactive_msgs::DisplayState& d) {
  if (d.scene.id != paged_task_ || d.feedback_count != paged_feedbacks_) {  // a new ranking shows ranks 1-3 again
    paged_task_ = d.scene.id;
    paged_feedbacks_ = d.feedback_count;
    pages_ = 0;
  }
  return d.other_paths && pages_ < settings_.browse_pages;
}

Status DemoUserRos::nextTask() {
  const auto before = display();
  sendMenu(kTaskMenuMarker, kNextTaskEntry);
  const bool moved = waitFor([&] { return display()->task_index != before->task_index; }, settings_.step_timeout);
  return moved ? Status::success() : Status::error(StatusCode::kInternalError, "the next task did not load");
}

Status DemoUserRos::correctInteractive(const Decision& decision) {
  const auto before = display();
  std::vector<std::size_t> shown(before->waypoint_indices.begin(), before->waypoint_indices.end());
  const std::size_t j = nearestWaypoint(shown, decision.waypoint);
  if (j >= decision.corrected.size()) return Status::error(StatusCode::kIndexOutOfRange, "no waypoint marker");
  const std::string marker = waypointMarkerName(j);
  const geometry_msgs::Pose from = before->top.front().object_poses.at(j);
  const Eigen::Isometry3d a = conversions::fromMsg(from);
  const Eigen::Isometry3d b = decision.corrected.waypoints[j].object;
  sendPose(marker, InteractiveMarkerFeedback::MOUSE_DOWN, from);
  for (int k = 1; k <= 10; ++k) {  // a drag, as Rviz reports it while the mouse moves
    const double s = k / 10.0;
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.linear() = Eigen::Quaterniond(a.rotation()).slerp(s, Eigen::Quaterniond(b.rotation())).toRotationMatrix();
    p.translation() = (1.0 - s) * a.translation() + s * b.translation();
    sendPose(marker, InteractiveMarkerFeedback::POSE_UPDATE, conversions::toMsg(p));
    ros::WallDuration(0.03).sleep();
  }
  sendPose(marker, InteractiveMarkerFeedback::MOUSE_UP, conversions::toMsg(b));
  if (!waitFor([&] { return display()->revision != before->revision || display()->last_status.code != 0; },
               settings_.step_timeout) ||
      !display()->correction_pending) {
    return Status::error(StatusCode::kInternalError,
                         "the drag of " + marker + " gave no correction: " + display()->last_status.message);
  }
  const auto corrected = display();
  sendMenu(kCorrectedPathMarker, kSubmitCorrectionEntry);
  waitFor([&] { return display()->feedback_messages > corrected->feedback_messages; }, settings_.step_timeout);
  if (display()->feedback_count <= before->feedback_count) return conversions::fromMsg(display()->last_status);
  return Status::success("interactive correction of waypoint " + std::to_string(j));
}

Status DemoUserRos::correctZeroG(const Decision& decision) {
  const auto before = display();
  const std::vector<std::size_t> through =
      decision.push_waypoints.empty() ? std::vector<std::size_t>{decision.waypoint} : decision.push_waypoints;
  const std::size_t j = through.front();
  // Play the top on the robot and take the wrist as it approaches waypoint j (the simulated Baxter corrects the
  // waypoint ahead of the arm).
  bool grasped = false;
  for (int attempt = 0; attempt < 2 && !grasped; ++attempt) {
    const auto d = display();
    sendMenu(pathMarkerName(1), kExecuteEntry);
    if (!waitFor([&] { return display()->robot_execution_id != d->robot_execution_id; }, settings_.step_timeout)) {
      return Status::error(StatusCode::kInternalError, "the robot did not start the top trajectory");
    }
    const std::uint32_t id = display()->robot_execution_id;
    waitFor(
        [&] {
          const auto r = robot();
          return r && r->execution_id == id &&
                 (r->next_waypoint >= j || r->state == State::FINISHED || r->state == State::ABORTED);
        },
        settings_.step_timeout);
    const auto r = robot();
    if (!r || r->execution_id != id || r->state != State::EXECUTING) continue;
    std_msgs::Bool hold;
    hold.data = true;
    grasp_pub_.publish(hold);
    grasped = waitFor([&] { return robot()->state == State::HELD; }, settings_.step_timeout);
  }
  if (!grasped)
    return Status::error(StatusCode::kInternalError, "could not take the wrist near waypoint " + std::to_string(j));
  // Guide the wrist through the better poses in order like a person pushing the cuff: past each on the way (within
  // 3 cm), onto the last one, for at most a few seconds per pose.
  ros::WallRate rate(50.0);
  for (std::size_t i = 0; i < through.size(); ++i) {
    const Eigen::Isometry3d target = decision.corrected.waypoints[through[i]].tool;
    const bool last = i + 1 == through.size();
    const double reach = last ? 0.01 : 0.03;
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(last ? 6.0 : 3.0);
    while (ros::ok() && ros::WallTime::now() < until) {
      const Eigen::Isometry3d wrist = conversions::fromMsg(robot()->tool_pose);
      if ((wrist.translation() - target.translation()).norm() < reach &&
          Eigen::AngleAxisd(target.rotation() * wrist.rotation().transpose()).angle() < 0.05) {
        break;
      }
      const auto w = guidingWrench(wrist, target, 150.0, 4.0, 15.0, 2.0);
      geometry_msgs::WrenchStamped wrench;
      wrench.header.stamp = ros::Time::now();
      wrench.header.frame_id = before->scene.header.frame_id;
      wrench.wrench.force.x = w[0];
      wrench.wrench.force.y = w[1];
      wrench.wrench.force.z = w[2];
      wrench.wrench.torque.x = w[3];
      wrench.wrench.torque.y = w[4];
      wrench.wrench.torque.z = w[5];
      wrench_pub_.publish(wrench);
      rate.sleep();
    }
  }
  const std::uint32_t corrections = robot()->corrections;
  std_msgs::Bool release;
  release.data = false;
  grasp_pub_.publish(release);
  waitFor([&] { return robot()->state != State::HELD && robot()->state != State::VALIDATING; }, settings_.step_timeout);
  if (robot()->corrections <= corrections) {
    return Status::error(StatusCode::kInternalError,
                         "the robot did not accept the zero-G correction: " + robot()->last_status.message);
  }
  if (!waitFor([&] { return display()->feedback_count > before->feedback_count; }, settings_.step_timeout)) {
    return Status::error(StatusCode::kInternalError,
                         "the marker server did not take up the zero-G correction: " + robot()->last_status.message);
  }
  return Status::success("zero-G correction near waypoint " + std::to_string(j));
}

void DemoUserRos::screenshot(const std::string& name) {
  if (settings_.screenshot_command.empty() || settings_.results_dir.empty()) return;
  std::error_code error;
  std::filesystem::create_directories(settings_.results_dir, error);
  ros::WallDuration(1.5).sleep();  // let Rviz draw the new state
  const std::string file = settings_.results_dir + "/" + name;
  // The command is a program and its arguments, run without a shell: a path in a parameter cannot become a command.
  std::vector<std::string> argv;
  std::istringstream words(settings_.screenshot_command);
  for (std::string word; words >> word;) {
    const std::size_t at = word.find("{file}");
    if (at != std::string::npos) word.replace(at, 6, file);
    argv.push_back(word);
  }
  std::vector<char*> args;
  for (std::string& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  pid_t pid = 0;
  int status = -1;
  if (::posix_spawnp(&pid, args[0], nullptr, nullptr, args.data(), environ) == 0 && ::waitpid(pid, &status, 0) == pid &&
      WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    stills_.push_back(name);
  } else {
    ROS_WARN_NAMED(kLogger, "screenshot command failed: %s", settings_.screenshot_command.c_str());
  }
}

DemoUserRos::TaskSummary DemoUserRos::beginTask(const coactive_msgs::DisplayState& d, const Scene& scene,
                                                const std::vector<Trajectory>& ranked,
                                                const std::vector<TaskSummary>& earlier) {
  TaskSummary task;
  task.task_id = scene.id;
  task.first = user_.judge(scene, ranked);
  task.revisit =
      std::any_of(earlier.begin(), earlier.end(), [&](const TaskSummary& t) { return t.task_id == scene.id; });
  task.kept = d.kept_ids.size();
  task.kept_on_top = std::find(d.kept_ids.begin(), d.kept_ids.end(), ranked.front().id) != d.kept_ids.end();
  task.proposed_on_top =
      std::find(d.proposed_ids.begin(), d.proposed_ids.end(), ranked.front().id) != d.proposed_ids.end();
  std::printf(
      "task %u/%u %s%s: %u candidates (%zu kept from earlier visits), top %s%s label %d, nDCG@1 %.2f "
      "nDCG@3 %.2f\n",
      d.task_index + 1, d.task_count, scene.id.c_str(), task.revisit ? " (again)" : "", d.num_candidates, task.kept,
      ranked.front().id.c_str(),
      task.kept_on_top ? " (a kept correction)" : (task.proposed_on_top ? " (a proposal)" : ""), task.first.top_label,
      task.first.ndcg_at_1, task.first.ndcg_at_3);
  std::fflush(stdout);
  screenshot("task" + std::to_string(d.task_index + 1) + "_before.png");
  return task;
}

Status DemoUserRos::act(const Decision& decision, const Scene& scene, const std::vector<Trajectory>& ranked,
                        TaskSummary* task, std::string* kind) {
  if (decision.kind == Decision::Kind::kPrefer) {
    *kind = "re-rank";
    const Status done = prefer(decision.rank);
    if (done.ok()) ++task->rerank;
    return done;
  }
  if (decision.kind == Decision::Kind::kShowOthers) {
    const Status done = showOthers();
    *kind = "other paths: " + done.message;
    return done;
  }
  if (settings_.correction == DemoUserRosSettings::Correction::kInteractive) {
    *kind = "interactive";
    const Status done = correctInteractive(decision);
    if (done.ok()) ++task->interactive;
    return done;
  }
  *kind = "zero-G";
  const std::string shown_id = ranked.front().id;
  const Status done = correctZeroG(decision);
  if (!done.ok()) return done;
  ++task->zero_g;
  // What the push made, judged like the candidates: the person sees whether the correction itself was good.
  Result<Trajectory> pushed = conversions::trajectoryFromMsg(robot()->corrected);
  if (pushed.ok()) {
    const RankingQuality made = user_.judge(scene, {pushed.value()});
    const RankingQuality aimed = user_.judge(scene, {decision.corrected});
    *kind += " of " + shown_id + " (label " + std::to_string(task->last.top_label) + "), the pushed path label " +
             std::to_string(made.top_label) + " (" + worstPenalty(user_.expert(), scene, pushed.value()) +
             "), aimed at label " + std::to_string(aimed.top_label) + " (" +
             worstPenalty(user_.expert(), scene, decision.corrected) + ")";
  }
  return done;
}

Status DemoUserRos::run() {
  ros::AsyncSpinner spinner(1);
  spinner.start();
  start_ = ros::WallTime::now();
  if (!waitFor([&] { return display() && !display()->ranked.empty(); }, settings_.step_timeout)) {
    return Status::error(StatusCode::kInternalError, "no display state from the marker server");
  }
  if (settings_.correction == DemoUserRosSettings::Correction::kZeroG &&
      !waitFor([&] { return robot() != nullptr; }, settings_.step_timeout)) {
    return Status::error(StatusCode::kInternalError, "no state from the robot " + settings_.robot_namespace);
  }
  ros::WallDuration(0.5).sleep();  // let the marker server's feedback subscriber connect to us

  std::vector<TaskSummary> tasks;
  int failures_in_a_row = 0;
  while (ros::ok()) {
    const auto d = display();
    Result<Scene> scene = conversions::sceneFromMsg(d->scene);
    if (!scene.ok()) return scene.status();
    Status ranked_status;
    const std::vector<Trajectory> ranked = rankedFrom(*d, &ranked_status);
    if (!ranked_status.ok()) return ranked_status;
    if (tasks.empty() || tasks.back().task_id != scene->id) {
      if (!tasks.empty()) failures_in_a_row = 0;
      tasks.push_back(beginTask(*d, scene.value(), ranked, tasks));
    }
    TaskSummary& task = tasks.back();
    task.last = user_.judge(scene.value(), ranked);
    const int feedbacks = static_cast<int>(d->feedback_count);
    const sim::WaypointCorrector corrector = handCorrector(services_, scene.value());
    const PushPreview push = zeroGPush(corrector);
    const bool zero_g = settings_.correction == DemoUserRosSettings::Correction::kZeroG;
    Status shown_status;
    const std::vector<Trajectory> shown = trajectoriesFrom(d->top, "top", &shown_status);
    if (!shown_status.ok()) return shown_status;
    Decision decision = user_.decide(scene.value(), shown, feedbacks + task.failed, corrector, zero_g ? &push : nullptr,
                                     mayShowOthers(*d));
    if (failures_in_a_row >= 2 && decision.kind != Decision::Kind::kSatisfied) {
      decision.kind = Decision::Kind::kGiveUp;
      decision.reason = "the interface did not take two feedbacks in a row";
    }
    Step step{d->task_index,
              scene->id,
              feedbacks,
              decisionName(decision.kind),
              task.last,
              d->weight_version,
              (ros::WallTime::now() - start_).toSec()};
    steps_.push_back(step);

    if (decision.kind == Decision::Kind::kSatisfied || decision.kind == Decision::Kind::kGiveUp) {
      task.satisfied = decision.kind == Decision::Kind::kSatisfied;
      task.end_reason = decision.reason;
      std::printf("  %s after %d feedbacks (%s): top %s label %d, nDCG@1 %.2f nDCG@3 %.2f\n",
                  task.satisfied ? "satisfied" : "gave up", feedbacks, decision.reason.c_str(),
                  ranked.front().id.c_str(), task.last.top_label, task.last.ndcg_at_1, task.last.ndcg_at_3);
      std::fflush(stdout);
      screenshot("task" + std::to_string(d->task_index + 1) + "_after.png");
      if (d->task_index + 1 >= d->task_count) break;
      const Status next = nextTask();
      if (!next.ok()) return next;
      continue;
    }

    std::string kind;
    const Status done = act(decision, scene.value(), ranked, &task, &kind);
    if (!done.ok()) {
      ++task.failed;
      ++failures_in_a_row;
    } else {
      failures_in_a_row = 0;
    }
    const auto after = display();
    Status after_status;
    const std::vector<Trajectory> now = rankedFrom(*after, &after_status);
    const RankingQuality q = after_status.ok() ? user_.judge(scene.value(), now) : task.last;
    const std::string what = decision.kind == Decision::Kind::kShowOthers
                                 ? std::string("  looks further down")
                                 : "  feedback " + std::to_string(after->feedback_count);
    const std::string worst = now.empty() ? "-" : worstPenalty(user_.expert(), scene.value(), now.front());
    std::printf("%s (%s: %s)%s -> top %s label %d (%s), nDCG@1 %.2f nDCG@3 %.2f, weights v%lu\n", what.c_str(),
                kind.c_str(), decision.reason.c_str(), done.ok() ? "" : (" FAILED: " + done.message).c_str(),
                now.empty() ? "-" : now.front().id.c_str(), q.top_label, worst.c_str(), q.ndcg_at_1, q.ndcg_at_3,
                static_cast<unsigned long>(after->weight_version));
    std::fflush(stdout);
  }
  const double seconds = (ros::WallTime::now() - start_).toSec();
  spinner.stop();
  return writeOutputs(tasks, seconds);
}

Status DemoUserRos::writeOutputs(const std::vector<TaskSummary>& tasks, double seconds) {
  if (settings_.results_dir.empty()) return Status::success();
  std::error_code error;
  std::filesystem::create_directories(settings_.results_dir, error);
  std::ofstream csv(settings_.results_dir + "/progress.csv");
  csv << "task,task_id,step,seconds,feedbacks,action,top_label,top_score,best_score,ndcg_at_1,ndcg_at_3,"
         "weight_version\n";
  for (std::size_t i = 0; i < steps_.size(); ++i) {
    const Step& s = steps_[i];
    csv << s.task + 1 << ',' << s.task_id << ',' << i << ',' << fixed(s.seconds, 2) << ',' << s.feedbacks << ','
        << s.action << ',' << s.quality.top_label << ',' << fixed(s.quality.top_score, 4) << ','
        << fixed(s.quality.best_score, 4) << ',' << fixed(s.quality.ndcg_at_1, 4) << ','
        << fixed(s.quality.ndcg_at_3, 4) << ',' << s.weight_version << '\n';
  }
  std::ofstream md(settings_.results_dir + "/summary.md");
  md << "# " << settings_.title << "\n\n"
     << "A simulated person (coactive_sim profile `" << user_.settings().profile << "`, user protocol `"
     << sim::protocolName(user_.settings().protocol) << "`, judgement noise " << user_.settings().judgement_noise
     << ", seed " << user_.settings().seed
     << ") trained the robot through the real interfaces: InteractiveMarkerFeedback on the marker server "
        "as Rviz publishes it"
     << (settings_.correction == DemoUserRosSettings::Correction::kZeroG
             ? ", and the grasp topic plus a guiding wrench on the simulated Baxter's wrist (zero-G)."
             : ", including 6-DoF waypoint drags (interactive feedback).")
     << " Labels and nDCG use the person's true, noise-free s* over the whole candidate set.\n\n"
     << "| task | re-rank | "
     << (settings_.correction == DemoUserRosSettings::Correction::kZeroG ? "zero-G" : "interactive")
     << " | failed | outcome | top label | nDCG@1 | nDCG@3 |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  int total = 0, satisfied = 0;
  for (const TaskSummary& t : tasks) {
    const int corrections = t.zero_g + t.interactive;
    total += t.rerank + corrections;
    satisfied += t.satisfied ? 1 : 0;
    md << "| " << t.task_id << " | " << t.rerank << " | " << corrections << " | " << t.failed << " | "
       << (t.satisfied ? "satisfied" : "gave up") << " | " << t.first.top_label << " → " << t.last.top_label << " | "
       << fixed(t.first.ndcg_at_1, 2) << " → " << fixed(t.last.ndcg_at_1, 2) << " | " << fixed(t.first.ndcg_at_3, 2)
       << " → " << fixed(t.last.ndcg_at_3, 2) << " |\n";
  }
  for (const TaskSummary& t : tasks) {
    if (!t.revisit) continue;
    const auto first =
        std::find_if(tasks.begin(), tasks.end(), [&](const TaskSummary& e) { return e.task_id == t.task_id; });
    md << "\nBack at " << t.task_id << " (a fresh sample of candidates): " << t.kept
       << " correction(s) from the earlier visit were kept by the learner and offered again; the top at the start was "
       << (t.kept_on_top ? "one of them"
                         : (t.proposed_on_top ? "a proposal for the learned preferences" : "a sampled trajectory"))
       << ", label " << t.first.top_label << " (the first visit started at label " << first->first.top_label
       << " and ended at " << first->last.top_label << ").\n";
  }
  md << "\n"
     << tasks.size() << " tasks, " << total << " feedbacks, satisfied on " << satisfied << ", " << fixed(seconds, 1)
     << " s of interaction. Per-step values: `progress.csv`; learning curve: `learning_curve.png`"
     << " (written by plot_demo.py).\n";
  if (!stills_.empty()) {
    md << "\n## Rviz stills (offscreen)\n\n";
    for (const std::string& still : stills_) md << "![" << still << "](" << still << ")\n";
  }
  if (!csv || !md) return Status::error(StatusCode::kStoreError, "could not write to " + settings_.results_dir);
  ROS_INFO_NAMED(kLogger, "wrote %s/summary.md and progress.csv", settings_.results_dir.c_str());
  return Status::success();
}

}  // namespace demo
}  // namespace coactive
