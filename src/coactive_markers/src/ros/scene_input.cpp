#include "coactive_markers/scene_input.h"

#include <tf2/exceptions.h>
#include <tf2_eigen/tf2_eigen.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "coactive_ros/conversions.h"

namespace coactive {
namespace markers {
namespace {

double snapped(double value) { return std::round(value / kPoseGrid) * kPoseGrid; }

void snapPose(geometry_msgs::Pose* pose) {
  pose->position.x = snapped(pose->position.x);
  pose->position.y = snapped(pose->position.y);
  pose->position.z = snapped(pose->position.z);
  geometry_msgs::Quaternion& q = pose->orientation;
  Eigen::Vector4d v(snapped(q.x), snapped(q.y), snapped(q.z), snapped(q.w));
  const double norm = v.norm();
  if (norm > 0.0 && std::isfinite(norm)) v /= norm;
  // q and -q are the same rotation; TF may return either. One sign (w > 0, or the first non-zero component
  // positive) so that equal rotations compare equal.
  for (const int k : {3, 0, 1, 2}) {  // w, then x, y, z
    if (v[k] == 0.0) continue;
    if (v[k] < 0.0) v = -v;
    break;
  }
  q.x = v[0];
  q.y = v[1];
  q.z = v[2];
  q.w = v[3];
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

}  // namespace

void snapScenePoses(coactive_msgs::Scene* scene) {
  for (coactive_msgs::SceneObject& object : scene->objects) snapPose(&object.pose);
  snapPose(&scene->goal_pose);
}

Status transformScenePoses(coactive_msgs::Scene* scene, const Eigen::Isometry3d& base_from_scene,
                           const std::string& base_frame) {
  coactive_msgs::Scene out = *scene;
  for (std::size_t i = 0; i < out.objects.size(); ++i) {
    coactive_msgs::SceneObject& object = out.objects[i];
    Result<Eigen::Isometry3d> pose =
        conversions::unitPoseFromMsg(object.pose, "scene.objects[" + std::to_string(i) + "] '" + object.id + "'.pose");
    if (!pose.ok()) return pose.status();
    object.pose = conversions::toMsg(base_from_scene * pose.value());
  }
  Result<Eigen::Isometry3d> goal = conversions::unitPoseFromMsg(out.goal_pose, "scene.goal_pose");
  if (!goal.ok()) return goal.status();
  out.goal_pose = conversions::toMsg(base_from_scene * goal.value());
  out.header.frame_id = base_frame;
  *scene = std::move(out);
  return Status::success();
}

Status fillStart(coactive_msgs::Scene* scene, const std::map<std::string, double>& positions) {
  std::vector<double> start;
  std::vector<std::string> missing;
  for (const std::string& name : scene->joint_names) {
    const auto found = positions.find(name);
    if (found == positions.end()) {
      missing.push_back(name);
      continue;
    }
    if (!std::isfinite(found->second)) {
      return Status::error(StatusCode::kNonFinite, "joint state of " + name + " is not finite");
    }
    start.push_back(found->second);
  }
  if (!missing.empty()) {
    return Status::error(StatusCode::kUnknownJoint, "no joint state for " + joinNames(missing));
  }
  scene->start_positions = std::move(start);
  return Status::success();
}

Status foldJointState(const sensor_msgs::JointState& state, std::map<std::string, double>* positions) {
  if (state.name.size() != state.position.size()) {
    return Status::error(StatusCode::kInvalidArgument, "joint state has " + std::to_string(state.name.size()) +
                                                           " names and " + std::to_string(state.position.size()) +
                                                           " positions");
  }
  for (const std::string& name : state.name) {
    if (name.empty()) return Status::error(StatusCode::kInvalidArgument, "joint state has an empty joint name");
  }
  for (std::size_t i = 0; i < state.name.size(); ++i) (*positions)[state.name[i]] = state.position[i];
  return Status::success();
}

SceneSource::SceneSource(ros::NodeHandle nh, const std::string& joint_states_topic)
    : listener_(buffer_, nh), spinner_(1, &queue_) {
  // The full MessageEvent (with the connection header, so the publisher's name is known).
  ros::SubscribeOptions options;
  options.initByFullCallbackType<const ros::MessageEvent<const sensor_msgs::JointState>&>(
      joint_states_topic, 50,
      [this](const ros::MessageEvent<const sensor_msgs::JointState>& event) { onJointState(event); });
  options.callback_queue = &queue_;
  joint_sub_ = nh.subscribe(options);
  spinner_.start();
}

SceneSource::~SceneSource() {
  joint_sub_.shutdown();
  spinner_.stop();
}

void SceneSource::onJointState(const ros::MessageEvent<const sensor_msgs::JointState>& event) {
  if (event.getPublisherName() == ros::this_node::getName()) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const Status folded = foldJointState(*event.getConstMessage(), &positions_);
  if (!folded.ok()) last_rejection_ = "from " + event.getPublisherName() + ": " + folded.message;
}

Result<coactive_msgs::Scene> SceneSource::resolve(coactive_msgs::Scene scene, const std::string& base_frame,
                                                  const std::vector<std::string>& default_joint_names, double timeout) {
  if (scene.joint_names.empty()) scene.joint_names = default_joint_names;
  if (scene.joint_names.empty()) {
    return Status::error(StatusCode::kInvalidArgument,
                         "scene.joint_names is empty and no task is shown to take "
                         "them from");
  }
  if (scene.start_positions.empty()) {
    const Status start = waitForStart(&scene, timeout);
    if (!start.ok()) return start;
  }
  if (scene.header.frame_id.empty()) return Status::error(StatusCode::kUnknownFrame, "scene.header.frame_id is empty");
  if (scene.header.frame_id != base_frame) {
    const Status transformed = transformToBase(&scene, base_frame, timeout);
    if (!transformed.ok()) return transformed;
  }
  snapScenePoses(&scene);
  return scene;
}

Status SceneSource::waitForStart(coactive_msgs::Scene* scene, double timeout) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  Status filled;
  std::string rejection;
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      filled = fillStart(scene, positions_);
      rejection = last_rejection_;
    }
    if (filled.ok() || filled.code != StatusCode::kUnknownJoint || std::chrono::steady_clock::now() >= deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (filled.ok()) return filled;
  std::string message = "start_positions is empty and " + joint_sub_.getTopic() + " gave " + filled.message +
                        " within " + std::to_string(timeout) + " s";
  if (joint_sub_.getNumPublishers() == 0) message += " (no other node publishes it)";
  if (!rejection.empty()) message += "; last joint state ignored " + rejection;
  return Status::error(filled.code, message);
}

Status SceneSource::transformToBase(coactive_msgs::Scene* scene, const std::string& base_frame, double timeout) {
  geometry_msgs::TransformStamped transform;
  try {
    transform =
        buffer_.lookupTransform(base_frame, scene->header.frame_id, scene->header.stamp, ros::Duration(timeout));
  } catch (const tf2::TransformException& error) {
    return Status::error(StatusCode::kUnknownFrame, "no transform from '" + scene->header.frame_id + "' to '" +
                                                        base_frame + "' within " + std::to_string(timeout) +
                                                        " s: " + error.what());
  }
  return transformScenePoses(scene, tf2::transformToEigen(transform), base_frame);
}

}  // namespace markers
}  // namespace coactive
