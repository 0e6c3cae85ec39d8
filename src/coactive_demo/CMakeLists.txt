cmake_minimum_required(VERSION 3.10)
project(coactive_demo)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS
  roscpp coactive_msgs coactive_ros coactive_planner coactive_learner coactive_markers coactive_sim geometry_msgs
  std_msgs visualization_msgs)
find_package(coactive_core REQUIRED)
find_package(Eigen3 REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES coactive_demo_user coactive_demo_study coactive_demo_ros
  CATKIN_DEPENDS roscpp coactive_msgs coactive_ros coactive_planner coactive_learner coactive_markers coactive_sim
  DEPENDS EIGEN3
)

# The simulated person (ROS-free): decisions from coactive_sim's simulated expert, nDCG from the learner's metrics.
add_library(coactive_demo_user src/demo_user.cpp)
target_include_directories(coactive_demo_user PUBLIC include ${EIGEN3_INCLUDE_DIR})
target_link_libraries(coactive_demo_user PUBLIC coactive_sim_users coactive_learner)

# The simulated user study online (ROS-free): DemoUsers of every profile in the marker server's InteractionSession,
# through the CoactiveServices interface.
add_library(coactive_demo_study src/user_study.cpp)
target_link_libraries(coactive_demo_study PUBLIC coactive_demo_user coactive_markers_core)

# ROS glue: what the person does through the interface (marker feedback as Rviz sends it, the robot's wrist) and
# the node.
add_library(coactive_demo_ros src/ros/demo_user_ros.cpp)
target_include_directories(coactive_demo_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(coactive_demo_ros PUBLIC coactive_demo_user coactive_markers_core coactive_planner_core
  coactive_ros ${catkin_LIBRARIES})
add_dependencies(coactive_demo_ros ${catkin_EXPORTED_TARGETS})
add_executable(demo_user_node src/nodes/demo_user_node.cpp)
target_link_libraries(demo_user_node coactive_demo_ros)
coactive_bind_loopback(demo_user_node)
add_executable(user_study_node src/nodes/user_study_node.cpp)
target_link_libraries(user_study_node coactive_demo_study coactive_demo_ros)
coactive_bind_loopback(user_study_node)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_demo_user test/test_demo_user.cpp)
  target_link_libraries(test_demo_user coactive_demo_user GTest::gtest_main)
  catkin_add_gtest(test_user_study test/test_user_study.cpp)
  target_link_libraries(test_user_study coactive_demo_study GTest::gtest_main)
endif()

install(TARGETS coactive_demo_user coactive_demo_study coactive_demo_ros demo_user_node user_study_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(PROGRAMS scripts/run_demo.py scripts/run_record.py scripts/plot_demo.py scripts/coactive_record.py scripts/run_study.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
