<?xml version="1.0"?>
<package format="2">
  <name>control_msgs</name>
  <version>1.5.2</version>
  <description>
    The FollowJointTrajectory action (and its JointTolerance message) of control_msgs 1.5, bundled by coactive for
    systems without control_msgs (Debian 12): the same definitions, so the same MD5 sums as upstream's, which real
    robot drivers check. Only this action is bundled. On a system that has control_msgs, build without this package
    (catkin_make -DCATKIN_BLACKLIST_PACKAGES=control_msgs) and coactive uses the system's.
  </description>
  <maintainer email="dev@coactive.invalid">coactive developers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>actionlib_msgs</depend>
  <depend>std_msgs</depend>
  <depend>trajectory_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
