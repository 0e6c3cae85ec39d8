// The bundled control_msgs/FollowJointTrajectory (src/control_msgs) has upstream's MD5 sums (control_msgs 1.5, the
// Noetic release; the values are those published with it and checked against a second public source), so a real
// robot driver's action server accepts its goals and its feedback and results decode.
#include <control_msgs/FollowJointTrajectoryAction.h>
#include <gtest/gtest.h>
#include <ros/message_traits.h>

#include <string>

namespace {

template <typename Message>
std::string md5() {
  return ros::message_traits::MD5Sum<Message>::value();
}

TEST(ControlMsgs, FollowJointTrajectoryMd5SumsEqualUpstream) {
  EXPECT_EQ(md5<control_msgs::FollowJointTrajectoryGoal>(), "69636787b6ecbde4d61d711979bc7ecb");
  EXPECT_EQ(md5<control_msgs::FollowJointTrajectoryResult>(), "493383b18409bfb604b4e26c676401d2");
  EXPECT_EQ(md5<control_msgs::FollowJointTrajectoryFeedback>(), "10817c60c2486ef6b33e97dcd87f4474");
  EXPECT_EQ(md5<control_msgs::FollowJointTrajectoryActionGoal>(), "cff5c1d533bf2f82dd0138d57f4304bb");
  EXPECT_EQ(md5<control_msgs::FollowJointTrajectoryActionResult>(), "c4fb3b000dc9da4fd99699380efcc5d9");
  EXPECT_EQ(md5<control_msgs::FollowJointTrajectoryActionFeedback>(), "d8920dc4eae9fc107e00999cce4be641");
  EXPECT_EQ(std::string(ros::message_traits::DataType<control_msgs::FollowJointTrajectoryActionGoal>::value()),
            "control_msgs/FollowJointTrajectoryActionGoal");
}

}  // namespace
