cmake_minimum_required(VERSION 3.10)
project(coactive_executor)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS roscpp actionlib control_msgs std_srvs coactive_msgs coactive_ros sensor_msgs std_msgs
  coactive_planner)
find_package(coactive_core REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES coactive_executor_core coactive_executor_ros
  CATKIN_DEPENDS roscpp actionlib control_msgs std_srvs coactive_msgs coactive_ros coactive_core sensor_msgs std_msgs
                 coactive_planner
)

# ROS-free core: settings, joint-name mapping, speed scaling, demonstrations as corrections.
add_library(coactive_executor_core src/executor.cpp src/correction_recorder.cpp)
target_include_directories(coactive_executor_core PUBLIC include)
target_link_libraries(coactive_executor_core PUBLIC coactive_core)

# Glue and node: the FollowJointTrajectory action client behind execute_trajectory / state / cancel.
add_library(coactive_executor_ros src/ros/executor_ros.cpp)
target_include_directories(coactive_executor_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(coactive_executor_ros PUBLIC coactive_executor_core coactive_ros coactive_planner_server
  ${catkin_LIBRARIES})
add_dependencies(coactive_executor_ros ${catkin_EXPORTED_TARGETS})
add_executable(executor_node src/nodes/executor_node.cpp)
target_link_libraries(executor_node coactive_executor_ros)
coactive_bind_loopback(executor_node)

# Benchmark (make bench): bench_recorder lands in devel/lib/coactive_executor/, where scripts/run_benchmarks.sh finds
# it. It reads the robot model from urdf/ with the planner core.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_recorder bench/bench_recorder.cpp)
  target_link_libraries(bench_recorder coactive_executor_core ${catkin_LIBRARIES} benchmark::benchmark)
  target_include_directories(bench_recorder PRIVATE ${catkin_INCLUDE_DIRS})
  set_target_properties(bench_recorder PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_executor test/test_executor.cpp test/test_correction_recorder.cpp)
  target_link_libraries(test_executor coactive_executor_core GTest::gtest_main)
endif()

install(TARGETS coactive_executor_core coactive_executor_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS executor_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
