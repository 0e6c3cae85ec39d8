cmake_minimum_required(VERSION 3.10)
project(control_msgs)

# See package.xml: control_msgs 1.5's FollowJointTrajectory, for systems without control_msgs.
find_package(catkin REQUIRED COMPONENTS message_generation actionlib_msgs std_msgs trajectory_msgs)
add_message_files(FILES JointTolerance.msg)
add_action_files(FILES FollowJointTrajectory.action)
generate_messages(DEPENDENCIES actionlib_msgs std_msgs trajectory_msgs)
catkin_package(CATKIN_DEPENDS message_runtime actionlib_msgs std_msgs trajectory_msgs)
