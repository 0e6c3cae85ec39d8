cmake_minimum_required(VERSION 3.10)
project(coactive_sim)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS coactive_planner coactive_learner coactive_ros roscpp roslib coactive_msgs
  geometry_msgs sensor_msgs std_msgs visualization_msgs interactive_markers actionlib control_msgs)
find_package(coactive_core REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES coactive_sim_users coactive_sim_eval coactive_sim_online coactive_baxter_sim coactive_baxter_sim_ros
  CATKIN_DEPENDS coactive_planner coactive_learner coactive_ros roscpp roslib coactive_msgs geometry_msgs sensor_msgs
                 std_msgs visualization_msgs interactive_markers actionlib control_msgs
  DEPENDS EIGEN3
)

# ---------------------------------------------------------------------------------------------------------------
# ROS-free cores.

# Simulated users: the hidden expert score s*, labels, feedback simulators. It must never include or link the
# learner's feature code (coactive_learner); test_independence checks that on the built library.
add_library(coactive_sim_users src/expert_geometry.cpp src/expert.cpp src/profiles.cpp src/feedback.cpp
  src/correction.cpp)
target_include_directories(coactive_sim_users PUBLIC include ${EIGEN3_INCLUDE_DIR})
target_link_libraries(coactive_sim_users PUBLIC coactive_planner_core coactive_core)

# Evaluation harness: task suites, candidate cache, the paper's protocol over coactive_learner's rankers, the report.
# It links the learner; the users library above must not.
add_library(coactive_sim_eval src/task_suite.cpp src/candidate_cache.cpp src/rankers.cpp src/evaluation.cpp
  src/report.cpp src/planner_backend.cpp src/sstar_diagnosis.cpp src/linear_ceiling.cpp)
target_include_directories(coactive_sim_eval PUBLIC include)
target_link_libraries(coactive_sim_eval PUBLIC coactive_sim_users coactive_learner coactive_planner_core yaml-cpp
  Threads::Threads)
add_executable(coactive_candidates src/tools/candidates_main.cpp)
target_link_libraries(coactive_candidates coactive_sim_eval)
add_executable(coactive_eval src/tools/eval_main.cpp)
target_link_libraries(coactive_eval coactive_sim_eval)

# Simulated Baxter: trajectory playback and zero-G wrist, on the planner core's robot model and collision world.
add_library(coactive_baxter_sim src/baxter_sim.cpp)
target_include_directories(coactive_baxter_sim PUBLIC include ${EIGEN3_INCLUDE_DIR})
target_link_libraries(coactive_baxter_sim PUBLIC coactive_planner_core coactive_core)

# ---------------------------------------------------------------------------------------------------------------
# ROS glue (src/ros/) and node mains (src/nodes/): the evaluation's online mode through planner_node and
# learner_node, and the simulated Baxter node; both call the services through coactive_ros's client.
add_library(coactive_sim_online src/ros/online.cpp src/ros/online_node.cpp)
target_include_directories(coactive_sim_online PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(coactive_sim_online PUBLIC coactive_sim_eval coactive_ros ${catkin_LIBRARIES})
add_dependencies(coactive_sim_online ${catkin_EXPORTED_TARGETS})
add_executable(eval_online_node src/nodes/eval_online_node.cpp)
target_link_libraries(eval_online_node coactive_sim_online)
coactive_bind_loopback(eval_online_node)

add_library(coactive_baxter_sim_ros src/ros/baxter_sim_ros.cpp)
target_include_directories(coactive_baxter_sim_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(coactive_baxter_sim_ros PUBLIC coactive_baxter_sim coactive_ros ${catkin_LIBRARIES})
add_dependencies(coactive_baxter_sim_ros ${catkin_EXPORTED_TARGETS})
add_executable(baxter_sim_node src/nodes/baxter_sim_node.cpp)
target_link_libraries(baxter_sim_node coactive_baxter_sim_ros)
coactive_bind_loopback(baxter_sim_node)

# ---------------------------------------------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  foreach(name test_expert test_feedback test_correction)
    catkin_add_gtest(${name} test/${name}.cpp)
    target_link_libraries(${name} coactive_sim_users GTest::gtest_main)
  endforeach()
  catkin_add_gtest(test_harness test/test_harness.cpp)
  target_link_libraries(test_harness coactive_sim_eval GTest::gtest_main)

  # What the independence test inspects: the users library's sources, link items, include path and built file.
  file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/users_library_manifest.txt CONTENT
"source_dir=${CMAKE_CURRENT_SOURCE_DIR}
sources=$<JOIN:$<TARGET_PROPERTY:coactive_sim_users,SOURCES>,;>
link=$<JOIN:$<TARGET_PROPERTY:coactive_sim_users,LINK_LIBRARIES>,;>
include_dirs=$<JOIN:$<TARGET_PROPERTY:coactive_sim_users,INCLUDE_DIRECTORIES>,;>
library=$<TARGET_FILE:coactive_sim_users>
")
  catkin_add_gtest(test_independence test/test_independence.cpp)
  target_link_libraries(test_independence GTest::gtest_main)
  target_compile_definitions(test_independence PRIVATE
    COACTIVE_SIM_MANIFEST="${CMAKE_CURRENT_BINARY_DIR}/users_library_manifest.txt")
  add_dependencies(test_independence coactive_sim_users)

  get_filename_component(BAXTER_SIM_PACKAGE_REAL_DIR "${CMAKE_CURRENT_SOURCE_DIR}" REALPATH)
  catkin_add_gtest(test_sstar_diagnosis test/test_sstar_diagnosis.cpp)
  target_compile_definitions(test_sstar_diagnosis PRIVATE COACTIVE_REPO_DIR="${BAXTER_SIM_PACKAGE_REAL_DIR}/../..")
  target_link_libraries(test_sstar_diagnosis coactive_sim_eval GTest::gtest_main)
  catkin_add_gtest(test_linear_ceiling test/test_linear_ceiling.cpp)
  target_link_libraries(test_linear_ceiling coactive_sim_eval GTest::gtest_main)
  catkin_add_gtest(test_baxter_sim test/test_baxter_sim.cpp)
  target_compile_definitions(test_baxter_sim PRIVATE COACTIVE_REPO_DIR="${BAXTER_SIM_PACKAGE_REAL_DIR}/../..")
  target_link_libraries(test_baxter_sim coactive_baxter_sim GTest::gtest_main)

  find_package(rostest REQUIRED)
  add_rostest_gtest(test_online_offline test/online_matches_offline.test test/test_online_offline.cpp)
  target_link_libraries(test_online_offline coactive_sim_online GTest::gtest)
endif()

install(TARGETS coactive_sim_users coactive_sim_eval coactive_sim_online coactive_baxter_sim coactive_baxter_sim_ros
  coactive_candidates coactive_eval eval_online_node baxter_sim_node
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(PROGRAMS scripts/plot_eval.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
