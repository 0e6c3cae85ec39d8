// Feedback parsing: each Rviz event on each marker kind, and every kind of malformed feedback is rejected with a
// reason.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "coactive_core/testing.h"
#include "coactive_markers/feedback.h"

namespace coactive {
namespace markers {
namespace {

using visualization_msgs::InteractiveMarkerFeedback;

class FeedbackTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_ = testing::makeScene();
    a_ = testing::makeTrajectory("a", 30, 0.1);
    b_ = testing::makeTrajectory("b", 30, 0.3);
    c_ = testing::makeTrajectory("c", 30, 0.5);
    shown_ = buildDisplay(scene_, {&a_, &b_, &c_}, std::nullopt, DisplaySettings{}).registry;
    with_correction_ = buildDisplay(scene_, {&a_, &b_, &c_}, Correction{a_, {10}}, DisplaySettings{}).registry;
  }

  static InteractiveMarkerFeedback feedback(const std::string& marker, std::uint8_t event) {
    InteractiveMarkerFeedback f;
    f.header.frame_id = "base";
    f.client_id = "/rviz/InteractiveMarkers";
    f.marker_name = marker;
    f.control_name = "menu";
    f.event_type = event;
    f.pose.orientation.w = 1.0;
    return f;
  }

  static InteractiveMarkerFeedback menu(const std::string& marker, std::uint32_t entry) {
    InteractiveMarkerFeedback f = feedback(marker, InteractiveMarkerFeedback::MENU_SELECT);
    f.menu_entry_id = entry;
    return f;
  }

  static std::string rejection(const FeedbackCommand& command) {
    const auto* r = std::get_if<Rejected>(&command);
    return r ? r->reason : std::string();
  }

  Scene scene_;
  Trajectory a_, b_, c_;
  MarkerRegistry shown_, with_correction_;
};

TEST_F(FeedbackTest, PreferOnRankThree) {
  const FeedbackCommand command = parseFeedback(menu("path_rank_3", kPreferEntry), shown_, "base");
  ASSERT_TRUE(std::holds_alternative<PreferCommand>(command)) << commandName(command) << rejection(command);
  EXPECT_EQ(std::get<PreferCommand>(command).rank, 3);
  EXPECT_EQ(std::get<PreferCommand>(parseFeedback(menu("path_rank_2", kPreferEntry), shown_, "base")).rank, 2);
}

TEST_F(FeedbackTest, NextTaskFromPathsAndTaskMenu) {
  EXPECT_TRUE(
      std::holds_alternative<NextTaskCommand>(parseFeedback(menu("path_rank_1", kNextTaskEntry), shown_, "base")));
  EXPECT_TRUE(
      std::holds_alternative<NextTaskCommand>(parseFeedback(menu(kTaskMenuMarker, kNextTaskEntry), shown_, "base")));
}

TEST_F(FeedbackTest, DragReleaseRequestsCorrectionWithNormalisedPose) {
  InteractiveMarkerFeedback preview = feedback("waypoint_10", InteractiveMarkerFeedback::POSE_UPDATE);
  preview.pose.position.x = 0.4;
  const FeedbackCommand dragging = parseFeedback(preview, shown_, "base");
  ASSERT_TRUE(std::holds_alternative<PreviewWaypointCommand>(dragging)) << commandName(dragging);
  EXPECT_EQ(std::get<PreviewWaypointCommand>(dragging).waypoint, 10u);
  EXPECT_NEAR(std::get<PreviewWaypointCommand>(dragging).object_pose.translation().x(), 0.4, 1e-12);
  InteractiveMarkerFeedback up = feedback("waypoint_10", InteractiveMarkerFeedback::MOUSE_UP);
  up.pose.position.x = 0.5;
  up.pose.position.z = 0.3;
  up.pose.orientation.w = 2.0;  // not normalised: Rviz sends unit quaternions, but scaling is harmless
  const FeedbackCommand command = parseFeedback(up, shown_, "base");
  ASSERT_TRUE(std::holds_alternative<CorrectWaypointCommand>(command)) << rejection(command);
  const auto& drag = std::get<CorrectWaypointCommand>(command);
  EXPECT_EQ(drag.waypoint, 10u);
  EXPECT_DOUBLE_EQ(drag.object_pose.translation().x(), 0.5);
  EXPECT_NEAR((drag.object_pose.linear() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
}

TEST_F(FeedbackTest, SubmitOnlyWhileACorrectionIsShown) {
  EXPECT_TRUE(std::holds_alternative<SubmitCorrectionCommand>(
      parseFeedback(menu(kCorrectedPathMarker, kSubmitCorrectionEntry), with_correction_, "base")));
  EXPECT_TRUE(std::holds_alternative<SubmitCorrectionCommand>(
      parseFeedback(menu("waypoint_10", kSubmitCorrectionEntry), with_correction_, "base")));
  EXPECT_TRUE(std::holds_alternative<DiscardCorrectionCommand>(
      parseFeedback(menu(kTaskMenuMarker, kDiscardCorrectionEntry), with_correction_, "base")));
  EXPECT_NE(rejection(parseFeedback(menu(kCorrectedPathMarker, kSubmitCorrectionEntry), shown_, "base")), "");
  EXPECT_NE(rejection(parseFeedback(menu("waypoint_10", kSubmitCorrectionEntry), shown_, "base")), "");
}

TEST_F(FeedbackTest, ExecuteOnlyWhereOffered) {
  DisplaySettings robot;
  robot.robot_menu = true;
  const MarkerRegistry with_robot = buildDisplay(scene_, {&a_, &b_, &c_}, std::nullopt, robot).registry;
  EXPECT_TRUE(
      std::holds_alternative<ExecuteCommand>(parseFeedback(menu("path_rank_1", kExecuteEntry), with_robot, "base")));
  EXPECT_NE(rejection(parseFeedback(menu("path_rank_2", kExecuteEntry), with_robot, "base")), "");
  EXPECT_NE(rejection(parseFeedback(menu("path_rank_1", kExecuteEntry), shown_, "base")), "");
}

TEST_F(FeedbackTest, ShowOtherPathsOnlyWhereOffered) {
  const MarkerRegistry paged =
      buildDisplay(scene_, ShownPaths({&a_, &b_, &c_}, {1, 2, 3}, true), std::nullopt, DisplaySettings{}).registry;
  for (const char* marker : {"path_rank_1", "path_rank_3", kTaskMenuMarker}) {
    const FeedbackCommand command = parseFeedback(menu(marker, kShowOthersEntry), paged, "base");
    EXPECT_TRUE(std::holds_alternative<ShowOthersCommand>(command)) << marker;
    EXPECT_STREQ(commandName(command), "show_others");
  }
  EXPECT_NE(rejection(parseFeedback(menu("path_rank_1", kShowOthersEntry), shown_, "base")), "");
}

TEST_F(FeedbackTest, HarmlessEventsAreNoOps) {
  EXPECT_TRUE(std::holds_alternative<NoOpCommand>(
      parseFeedback(feedback("path_rank_2", InteractiveMarkerFeedback::KEEP_ALIVE), shown_, "base")));
  EXPECT_TRUE(std::holds_alternative<NoOpCommand>(
      parseFeedback(feedback("path_rank_2", InteractiveMarkerFeedback::MOUSE_DOWN), shown_, "base")));
  EXPECT_TRUE(std::holds_alternative<NoOpCommand>(
      parseFeedback(feedback("path_rank_2", InteractiveMarkerFeedback::MOUSE_UP), shown_, "base")));
}

TEST_F(FeedbackTest, UnknownMarkerRejected) {
  EXPECT_NE(rejection(parseFeedback(menu("path_rank_4", kPreferEntry), shown_, "base")).find("unknown marker"),
            std::string::npos);
  EXPECT_NE(rejection(parseFeedback(menu("", kPreferEntry), shown_, "base")), "");
  EXPECT_NE(rejection(parseFeedback(feedback("waypoint_11", InteractiveMarkerFeedback::MOUSE_UP), shown_, "base")), "");
}

TEST_F(FeedbackTest, UnknownMenuEntryRejected) {
  EXPECT_NE(rejection(parseFeedback(menu("path_rank_3", 99), shown_, "base")).find("menu_entry_id 99"),
            std::string::npos);
  EXPECT_NE(rejection(parseFeedback(menu("path_rank_3", 0), shown_, "base")), "");
  // "prefer" is not offered on the top path.
  EXPECT_NE(rejection(parseFeedback(menu("path_rank_1", kPreferEntry), shown_, "base")), "");
}

TEST_F(FeedbackTest, NonFinitePoseRejected) {
  for (int field = 0; field < 7; ++field) {
    InteractiveMarkerFeedback f = feedback("waypoint_10", InteractiveMarkerFeedback::MOUSE_UP);
    double* values[] = {&f.pose.position.x,    &f.pose.position.y,    &f.pose.position.z,   &f.pose.orientation.x,
                        &f.pose.orientation.y, &f.pose.orientation.z, &f.pose.orientation.w};
    *values[field] = field % 2 ? std::numeric_limits<double>::quiet_NaN() : std::numeric_limits<double>::infinity();
    EXPECT_NE(rejection(parseFeedback(f, shown_, "base")).find("non-finite"), std::string::npos) << field;
  }
  InteractiveMarkerFeedback zero = feedback("waypoint_10", InteractiveMarkerFeedback::POSE_UPDATE);
  zero.pose.orientation.w = 0.0;
  EXPECT_NE(rejection(parseFeedback(zero, shown_, "base")).find("zero quaternion"), std::string::npos);
  InteractiveMarkerFeedback nan_menu = menu("path_rank_3", kPreferEntry);
  nan_menu.pose.position.y = std::nan("");
  EXPECT_NE(rejection(parseFeedback(nan_menu, shown_, "base")), "");
}

TEST_F(FeedbackTest, WrongEventTypeRejected) {
  EXPECT_NE(rejection(parseFeedback(feedback("path_rank_1", 17), shown_, "base")).find("event_type 17"),
            std::string::npos);
  EXPECT_NE(rejection(parseFeedback(feedback("path_rank_2", InteractiveMarkerFeedback::BUTTON_CLICK), shown_, "base")),
            "");
  EXPECT_NE(rejection(parseFeedback(feedback("path_rank_2", InteractiveMarkerFeedback::POSE_UPDATE), shown_, "base")),
            "");
}

TEST_F(FeedbackTest, PoseInAnotherFrameRejected) {
  InteractiveMarkerFeedback f = feedback("waypoint_10", InteractiveMarkerFeedback::MOUSE_UP);
  f.header.frame_id = "world";
  EXPECT_NE(rejection(parseFeedback(f, shown_, "base")).find("'world'"), std::string::npos);
}

}  // namespace
}  // namespace markers
}  // namespace coactive
