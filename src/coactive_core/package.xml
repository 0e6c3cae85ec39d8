<?xml version="1.0"?>
<package format="2">
  <name>coactive_core</name>
  <version>0.1.0</version>
  <description>
    The ROS-free model shared by every package of the coactive stack: status codes and results, the task scene
    (objects, attributes, held object, start and goal), annotated trajectories, the scene YAML task files and the FCL
    geometry of the shapes. Depends on Eigen, yaml-cpp and FCL only.
  </description>
  <maintainer email="dev@coactive.invalid">coactive developers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>libfcl-dev</depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>
</package>
