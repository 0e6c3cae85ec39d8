#pragma once
// Intake of the InteractiveMarkerFeedback that Rviz (or any client) publishes: received on a thread of its own, so a
// flood of messages never starves a real click (up to a burst of 20000 waiting messages; beyond that roscpp drops
// the oldest, which could be one). Each message is screened there against a copy of the markers shown
// (parseFeedback); malformed ones are counted, logged and dropped at once, the rest wait, in arrival order, for the
// thread that owns the session to drain them. A drain drops POSE_UPDATEs superseded by a later POSE_UPDATE or
// MOUSE_UP of the same marker (only the latest drag pose matters), never a click.
//
// Threading: the subscriber runs on the intake's own spinner thread; show(), drain() and the counters may be called
// from any thread.

#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <visualization_msgs/InteractiveMarkerFeedback.h>

#include <atomic>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "coactive_markers/display.h"

namespace coactive {
namespace markers {

class FeedbackIntake {
 public:
  /// Subscribes to `topic` (resolved in `nh`) on the intake thread.
  FeedbackIntake(ros::NodeHandle nh, const std::string& topic);
  ~FeedbackIntake();
  FeedbackIntake(const FeedbackIntake&) = delete;
  FeedbackIntake& operator=(const FeedbackIntake&) = delete;

  /// The markers shown now and their frame; until the first call (or with `shown` empty) everything is rejected
  /// as "no task loaded".
  void show(const MarkerRegistry& shown, const std::string& frame_id);
  /// The screened messages received since the last drain, oldest first, superseded drag poses left out (their
  /// number in `superseded`, when given).
  std::vector<visualization_msgs::InteractiveMarkerFeedback> drain(std::uint32_t* superseded = nullptr);
  /// Screens and queues one message as the subscriber does (for tests and callers with their own transport).
  void receive(const visualization_msgs::InteractiveMarkerFeedback& feedback);

  std::uint32_t received() const { return received_; }
  std::uint32_t rejected() const { return rejected_; }
  /// Of the received messages, those rejected on arrival (never queued): handled as soon as they came.
  std::uint32_t rejectedOnArrival() const { return rejected_on_arrival_; }
  std::string lastRejection() const;
  /// Counts a rejection found later, by the owner (a message that no longer fits when it is drained).
  void countRejection(const std::string& reason);

 private:
  void onFeedback(const visualization_msgs::InteractiveMarkerFeedbackConstPtr& feedback);

  ros::NodeHandle nh_;
  ros::CallbackQueue queue_;
  ros::Subscriber subscriber_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;

  mutable std::mutex mutex_;  ///< guards everything below
  MarkerRegistry shown_;
  std::string frame_id_;
  std::deque<visualization_msgs::InteractiveMarkerFeedback> inbox_;
  std::string last_rejection_;
  ros::WallTime log_window_;
  int logged_in_window_ = 0;
  int silenced_in_window_ = 0;
  std::atomic<std::uint32_t> received_{0};
  std::atomic<std::uint32_t> rejected_{0};
  std::atomic<std::uint32_t> rejected_on_arrival_{0};
};

}  // namespace markers
}  // namespace coactive
