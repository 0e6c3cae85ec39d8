cmake_minimum_required(VERSION 3.10)
project(coactive_planner)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS roscpp roslib coactive_msgs coactive_ros geometry_msgs shape_msgs trajectory_msgs)
find_package(coactive_core REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(fcl REQUIRED)
find_package(assimp REQUIRED)
find_package(ompl REQUIRED)
find_package(Threads REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES coactive_planner_core coactive_planner_server
  CATKIN_DEPENDS coactive_core coactive_ros roscpp roslib coactive_msgs geometry_msgs shape_msgs trajectory_msgs
  DEPENDS EIGEN3
)

# ROS-free core: robot model (urdfdom), collision world (FCL), sampler (OMPL).
add_library(coactive_planner_core src/robot_model.cpp src/collision_mesh.cpp
  src/collision_world.cpp src/path_tools.cpp src/joint_space_planner.cpp src/detour.cpp src/generators.cpp
  src/path_optimizer.cpp
  src/sampler.cpp src/planner.cpp src/planner_correction.cpp src/planner_propose.cpp src/deformation.cpp
  src/ompl_logging.cpp)
target_include_directories(coactive_planner_core PUBLIC include ${urdfdom_INCLUDE_DIRS} ${OMPL_INCLUDE_DIRS})
target_link_libraries(coactive_planner_core PUBLIC coactive_core_fcl ${urdfdom_LIBRARIES} fcl ${OMPL_LIBRARIES}
  Threads::Threads PRIVATE assimp::assimp)

# Task-file generator: tasks/<setting>/*.yaml from tools/suites/<setting>.yaml (tasks/README.md).
add_executable(coactive_make_tasks tools/make_tasks.cpp)
target_link_libraries(coactive_make_tasks coactive_planner_core yaml-cpp)

# Glue and node: planner_node serves sample_trajectories, complete_trajectory and correct_waypoint.
add_library(coactive_planner_server src/ros/planner_server.cpp)
target_include_directories(coactive_planner_server PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(coactive_planner_server PUBLIC coactive_ros coactive_planner_core ${catkin_LIBRARIES})
add_dependencies(coactive_planner_server ${catkin_EXPORTED_TARGETS})
add_executable(planner_node src/nodes/planner_node.cpp)
target_link_libraries(planner_node coactive_planner_server)
coactive_bind_loopback(planner_node)

# Benchmark (make bench): bench_sampler lands in devel/lib/coactive_planner/, where scripts/run_benchmarks.sh finds it.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_sampler bench/bench_sampler.cpp)
  target_link_libraries(bench_sampler coactive_planner_core benchmark::benchmark)
  target_include_directories(bench_sampler PRIVATE test)  # the reference checker shared with the tests
  set_target_properties(bench_sampler PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

if(CATKIN_ENABLE_TESTING)
  # Robot models and task files (urdf/, tasks/). The reference robots are in ../shared beside the repository.
  get_filename_component(COACTIVE_PACKAGE_REAL_DIR "${CMAKE_CURRENT_SOURCE_DIR}" REALPATH)
  get_filename_component(COACTIVE_REPO_DIR "${COACTIVE_PACKAGE_REAL_DIR}/../.." ABSOLUTE)
  get_filename_component(COACTIVE_REFERENCE_DIR "${COACTIVE_REPO_DIR}/../shared/reference" ABSOLUTE)
  set(COACTIVE_MODEL_PATHS COACTIVE_REPO_DIR="${COACTIVE_REPO_DIR}" COACTIVE_REFERENCE_DIR="${COACTIVE_REFERENCE_DIR}")
  catkin_add_gtest(test_urdf_models test/test_urdf_models.cpp)
  target_compile_definitions(test_urdf_models PRIVATE ${COACTIVE_MODEL_PATHS})
  target_include_directories(test_urdf_models PRIVATE ${EIGEN3_INCLUDE_DIR} ${urdfdom_INCLUDE_DIRS})
  target_link_libraries(test_urdf_models ${urdfdom_LIBRARIES} GTest::gtest_main)
  find_package(kdl_parser REQUIRED)
  find_package(orocos_kdl REQUIRED)
  catkin_add_gtest(test_robot_model test/test_robot_model.cpp)
  target_compile_definitions(test_robot_model PRIVATE ${COACTIVE_MODEL_PATHS})
  target_include_directories(test_robot_model PRIVATE ${kdl_parser_INCLUDE_DIRS} ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(test_robot_model coactive_planner_core ${kdl_parser_LIBRARIES} ${orocos_kdl_LIBRARIES}
    GTest::gtest_main)
  catkin_add_gtest(test_task_files test/test_task_files.cpp)
  target_compile_definitions(test_task_files PRIVATE ${COACTIVE_MODEL_PATHS})
  target_link_libraries(test_task_files coactive_planner_core GTest::gtest_main)

  # Collision world, path tools, sampler and planner core (no roscore).
  foreach(planner_test test_collision_world test_collision_mesh test_path_tools test_sampler test_planner test_detour
                       test_deformation test_path_optimizer test_planner_propose)
    catkin_add_gtest(${planner_test} test/${planner_test}.cpp)
    target_compile_definitions(${planner_test} PRIVATE ${COACTIVE_MODEL_PATHS}
      COACTIVE_PLANNER_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test")
    target_link_libraries(${planner_test} coactive_planner_core GTest::gtest_main)
  endforeach()

  # planner_node through its services (rostest). The .test files find the robots and fixtures relative to their
  # own location; the same test node runs on the reference Baxter, our Baxter and our PR2.
  find_package(rostest REQUIRED)
  add_rostest_gtest(test_planner_services test/planner_reference_baxter.test test/ros/planner_services_test.cpp)
  add_rostest(test/planner_baxter.test DEPENDENCIES test_planner_services)
  add_rostest(test/planner_pr2.test DEPENDENCIES test_planner_services)
  add_rostest_gtest(test_planner_bad_input test/planner_bad_input.test test/ros/planner_bad_input_test.cpp)
  add_rostest_gtest(test_planner_startup test/planner_startup.test test/ros/planner_startup_test.cpp)
  add_rostest_gtest(test_planner_deadline test/planner_deadline.test test/ros/planner_deadline_test.cpp)
  target_compile_definitions(test_planner_startup PRIVATE PLANNER_NODE_BINARY="$<TARGET_FILE:planner_node>")
  foreach(rostest_node test_planner_services test_planner_bad_input test_planner_startup test_planner_deadline)
    target_link_libraries(${rostest_node} coactive_ros coactive_planner_core GTest::gtest)
    add_dependencies(${rostest_node} planner_node)
  endforeach()
  # launch/planner.launch is exercised by planner_baxter.test and planner_pr2.test, which include it
  # (roslaunch_add_file_check cannot check a launch file outside a package: rospkg resolves its real path).
endif()

install(TARGETS coactive_planner_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS coactive_planner_server planner_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
