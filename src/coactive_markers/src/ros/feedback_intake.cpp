#include "coactive_markers/feedback_intake.h"

#include <set>
#include <utility>

#include "coactive_markers/feedback.h"

namespace coactive {
namespace markers {
namespace {

constexpr char kLogger[] = "coactive.markers.intake";
// Messages waiting for the screening thread before roscpp drops the oldest: a burst longer than this can cost a
// click. 20000 feedback messages are a few MB; the markers_feedback rostest floods 3000 in a burst (with 2000 the
// queue overflowed on a loaded machine: 120 junk messages dropped).
constexpr std::size_t kSubscriberQueue = 20000;
constexpr int kLoggedPerSecond = 20;  ///< rejections logged one by one per second; more are summed up

using visualization_msgs::InteractiveMarkerFeedback;

}  // namespace

FeedbackIntake::FeedbackIntake(ros::NodeHandle nh, const std::string& topic) : nh_(std::move(nh)) {
  ros::SubscribeOptions options = ros::SubscribeOptions::create<InteractiveMarkerFeedback>(
      topic, kSubscriberQueue, [this](const auto& feedback) { onFeedback(feedback); }, ros::VoidPtr(), &queue_);
  subscriber_ = nh_.subscribe(options);
  spinner_ = std::make_unique<ros::AsyncSpinner>(1, &queue_);
  spinner_->start();
}

FeedbackIntake::~FeedbackIntake() {
  spinner_->stop();
  subscriber_.shutdown();
}

void FeedbackIntake::show(const MarkerRegistry& shown, const std::string& frame_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  shown_ = shown;
  frame_id_ = frame_id;
}

void FeedbackIntake::onFeedback(const visualization_msgs::InteractiveMarkerFeedbackConstPtr& feedback) {
  receive(*feedback);
}

void FeedbackIntake::receive(const InteractiveMarkerFeedback& feedback) {
  ++received_;
  std::lock_guard<std::mutex> lock(mutex_);
  const FeedbackCommand command =
      shown_.empty() ? FeedbackCommand{Rejected{"feedback on marker '" + feedback.marker_name + "': no task loaded"}}
                     : parseFeedback(feedback, shown_, frame_id_);
  const auto* rejected = std::get_if<Rejected>(&command);
  if (!rejected) {
    inbox_.push_back(feedback);
    return;
  }
  ++rejected_;
  ++rejected_on_arrival_;
  last_rejection_ = rejected->reason;
  const ros::WallTime now = ros::WallTime::now();
  if ((now - log_window_).toSec() >= 1.0) {
    if (silenced_in_window_ > 0) {
      ROS_WARN_NAMED(kLogger, "%d more malformed feedback messages ignored in the last second", silenced_in_window_);
    }
    log_window_ = now;
    logged_in_window_ = silenced_in_window_ = 0;
  }
  if (logged_in_window_++ < kLoggedPerSecond) {
    ROS_WARN_NAMED(kLogger, "ignored %s", rejected->reason.c_str());
  } else {
    ++silenced_in_window_;
  }
}

std::vector<InteractiveMarkerFeedback> FeedbackIntake::drain(std::uint32_t* superseded) {
  std::deque<InteractiveMarkerFeedback> batch;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    batch.swap(inbox_);
  }
  // Newest first: keep a POSE_UPDATE only when no later POSE_UPDATE or MOUSE_UP of its marker follows.
  std::set<std::string> moved_later;
  std::vector<InteractiveMarkerFeedback> kept;
  for (auto it = batch.rbegin(); it != batch.rend(); ++it) {
    const bool pose_event = it->event_type == InteractiveMarkerFeedback::POSE_UPDATE ||
                            it->event_type == InteractiveMarkerFeedback::MOUSE_UP;
    if (it->event_type == InteractiveMarkerFeedback::POSE_UPDATE && moved_later.count(it->marker_name)) continue;
    if (pose_event) moved_later.insert(it->marker_name);
    kept.push_back(std::move(*it));
  }
  if (superseded) *superseded = static_cast<std::uint32_t>(batch.size() - kept.size());
  return std::vector<InteractiveMarkerFeedback>(std::make_move_iterator(kept.rbegin()),
                                                std::make_move_iterator(kept.rend()));
}

std::string FeedbackIntake::lastRejection() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_rejection_;
}

void FeedbackIntake::countRejection(const std::string& reason) {
  ++rejected_;
  std::lock_guard<std::mutex> lock(mutex_);
  last_rejection_ = reason;
}

}  // namespace markers
}  // namespace coactive
