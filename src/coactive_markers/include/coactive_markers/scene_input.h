#pragma once
// Scenes given at run time (the marker server's ~set_scene, coactive_msgs/SetScene): a perception pipeline's or a
// script's scene, with poses in any TF frame and perhaps no start configuration. The planner and the learner take a
// scene only in the planning chain's base link with its start filled in; SceneSource::resolve makes one such scene:
//   1. joint_names: empty ones become those of the task shown (same robot, same chain);
//   2. start_positions: empty ones are filled from the latest position of each joint on /joint_states;
//   3. every object pose and the goal pose are transformed into the base link (tf2, at header.stamp; 0: the latest);
//      the held object's grasp is relative to the tool and stays as it is;
//   4. every pose is snapped to a 1e-9 grid (kPoseGrid), quaternions given one sign.
//
// Why the grid: TF composes poses in floating point, so a scene sent in a camera frame arrives in the base link a
// few ulp away from the same scene sent there directly, and the sampler's optimising generator (STOMP's accept and
// reject steps) can turn an ulp into a different candidate. Snapped to a nanometre both arrive bit-identical (unless
// a coordinate lies within a few ulp of a grid boundary, about one in 10^7), so a scene gives the same candidates
// whichever frame it was sent in. A nanometre is far below what any sensor or TF tree resolves.
//
// The pure steps are free functions (tested without a master); SceneSource adds the TF buffer and the joint-state
// listener. Threading: SceneSource listens on its own threads (TF's listener thread, and one spinner for the joint
// states), so resolve() may wait for either from inside a callback of the global queue; resolve() itself is called
// from one thread at a time.

#include <coactive_msgs/Scene.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <Eigen/Geometry>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "coactive_core/status.h"

namespace coactive {
namespace markers {

/// m, and per unit-quaternion component: the grid resolved poses are snapped to.
constexpr double kPoseGrid = 1e-9;

/// Rounds every object pose and the goal pose of `scene` to kPoseGrid (the quaternion rounded, normalised and given
/// one sign: w > 0, or the first non-zero of x, y, z positive when w = 0).
void snapScenePoses(coactive_msgs::Scene* scene);

/// Expresses every object pose and the goal pose of `scene` in `base_frame`, given `base_from_scene` (maps
/// coordinates of the scene's frame to the base frame), and sets header.frame_id. NON_FINITE / INVALID_ARGUMENT
/// naming the pose at fault (a non-finite number, a zero quaternion); `scene` is unchanged then.
Status transformScenePoses(coactive_msgs::Scene* scene, const Eigen::Isometry3d& base_from_scene,
                           const std::string& base_frame);

/// Fills an empty start_positions in joint_names order from `positions` (joint name -> position). UNKNOWN_JOINT
/// naming every joint `positions` lacks; NON_FINITE naming a non-finite one; `scene` is unchanged on failure.
Status fillStart(coactive_msgs::Scene* scene, const std::map<std::string, double>& positions);

/// Folds one JointState into `positions` (name -> latest position). INVALID_ARGUMENT when its name and position
/// arrays differ in length or a name is empty (nothing is folded then).
Status foldJointState(const sensor_msgs::JointState& state, std::map<std::string, double>* positions);

class SceneSource {
 public:
  /// Listens to TF and to `joint_states_topic` (resolved in `nh`). Joint states this node publishes itself (the
  /// marker server's animation) are ignored: they show the animation, not the robot.
  SceneSource(ros::NodeHandle nh, const std::string& joint_states_topic);
  ~SceneSource();
  SceneSource(const SceneSource&) = delete;
  SceneSource& operator=(const SceneSource&) = delete;

  /// The scene as the planner takes it (steps 1-4 above), waiting at most `timeout` s for the transform and for
  /// every joint. UNKNOWN_FRAME (no transform from header.frame_id to `base_frame` in time, with tf2's reason),
  /// UNKNOWN_JOINT (joints /joint_states did not carry in time), INVALID_ARGUMENT (no joint names at all), or the
  /// pose errors of transformScenePoses.
  Result<coactive_msgs::Scene> resolve(coactive_msgs::Scene scene, const std::string& base_frame,
                                       const std::vector<std::string>& default_joint_names, double timeout);

 private:
  void onJointState(const ros::MessageEvent<const sensor_msgs::JointState>& event);
  Status waitForStart(coactive_msgs::Scene* scene, double timeout);
  Status transformToBase(coactive_msgs::Scene* scene, const std::string& base_frame, double timeout);

  tf2_ros::Buffer buffer_;
  tf2_ros::TransformListener listener_;
  ros::CallbackQueue queue_;
  ros::AsyncSpinner spinner_;
  ros::Subscriber joint_sub_;
  std::mutex mutex_;
  std::map<std::string, double> positions_;  ///< latest position of every joint seen; guarded by mutex_
  std::string last_rejection_;               ///< why the last joint state was not folded; guarded by mutex_
};

}  // namespace markers
}  // namespace coactive
