cmake_minimum_required(VERSION 3.10)
project(coactive_learner)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS coactive_ros coactive_msgs roscpp)
find_package(coactive_core REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(fcl REQUIRED)
find_package(dlib REQUIRED)
find_package(Threads REQUIRED)

# The learner needs no robot model and no planner: its core links the model (coactive_core, coactive_core_fcl),
# its glue the thin ROS layer (coactive_ros). test_layering checks that learner_node never links OMPL.
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES coactive_learner coactive_weight_store coactive_learner_service coactive_learner_ros
  CATKIN_DEPENDS coactive_core coactive_ros coactive_msgs roscpp
  DEPENDS EIGEN3
)

# ---------------------------------------------------------------------------------------------------------------
# ROS-free core: features, rankers (TPP and the baselines), metrics.
add_library(coactive_learner
  src/feature_layout.cpp
  src/distance.cpp
  src/spectrum.cpp
  src/features.cpp
  src/candidate_set.cpp
  src/ranker.cpp
  src/tpp.cpp
  src/tpp_variants.cpp
  src/metrics.cpp
  src/baselines.cpp
  src/svm_rankers.cpp
)
target_include_directories(coactive_learner PUBLIC include ${EIGEN3_INCLUDE_DIR})
target_link_libraries(coactive_learner PUBLIC coactive_core PRIVATE coactive_core_fcl fcl dlib::dlib Threads::Threads)

# Synthetic scenes, trajectories and a hidden preference for the tests and the benchmarks (not installed).
add_library(coactive_learner_synthetic STATIC test/support/synthetic.cpp)
target_include_directories(coactive_learner_synthetic PUBLIC test/support)
target_link_libraries(coactive_learner_synthetic PUBLIC coactive_learner)

# ---------------------------------------------------------------------------------------------------------------
# Tests (no roscore).
if(CATKIN_ENABLE_TESTING)
  foreach(name test_distance test_features test_ranker test_tpp_variants test_metrics test_baselines)
    catkin_add_gtest(${name} test/${name}.cpp WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/test)
    target_link_libraries(${name} coactive_learner_synthetic coactive_learner fcl GTest::gtest_main)
  endforeach()
endif()

# ---------------------------------------------------------------------------------------------------------------
# Benchmarks: bench_learner lands in devel/lib/coactive_learner/, where scripts/run_benchmarks.sh finds it.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_learner bench/bench_learner.cpp)
  target_link_libraries(bench_learner coactive_learner_synthetic coactive_learner benchmark::benchmark)
  set_target_properties(bench_learner PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

# ---------------------------------------------------------------------------------------------------------------
# Weight store (ROS-free core): versioned weights per profile, journal, snapshots, recovery (weight_store.h).
add_library(coactive_weight_store
  src/store_format.cpp
  src/store_io.cpp
  src/store_state.cpp
  src/store_recovery.cpp
  src/weight_store.cpp
  src/store_tool.cpp
  src/kept_corrections.cpp
)
target_include_directories(coactive_weight_store PUBLIC include)
target_link_libraries(coactive_weight_store PUBLIC coactive_core)
# coactive_store_tool check|repair DIR: the operator's way out of a damaged store (store_tool.h).
add_executable(coactive_store_tool src/nodes/store_tool_main.cpp)
target_link_libraries(coactive_store_tool coactive_weight_store coactive_learner)
install(TARGETS coactive_store_tool RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_weight_store test/test_weight_store.cpp)
  target_link_libraries(test_weight_store coactive_weight_store GTest::gtest_main)
  catkin_add_gtest(test_kept_corrections test/test_kept_corrections.cpp)
  target_link_libraries(test_kept_corrections coactive_weight_store coactive_learner_synthetic GTest::gtest_main)
endif()
if(TARGET benchmark::benchmark)
  add_executable(bench_store bench/bench_store.cpp)
  target_link_libraries(bench_store coactive_weight_store benchmark::benchmark)
  set_target_properties(bench_store PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
endif()
install(TARGETS coactive_weight_store
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

# ---------------------------------------------------------------------------------------------------------------
# learner_node: the service core (ROS-free: validation, ranking, TPP feedback into the store), its ROS glue
# (parameters, msg conversion) and the node main.
add_library(coactive_learner_service src/learner_service.cpp)
target_link_libraries(coactive_learner_service PUBLIC coactive_learner coactive_weight_store)
add_library(coactive_learner_ros src/ros/learner_ros.cpp)
target_include_directories(coactive_learner_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(coactive_learner_ros PUBLIC coactive_learner_service coactive_ros)
add_dependencies(coactive_learner_ros ${catkin_EXPORTED_TARGETS})
add_executable(learner_node src/nodes/learner_node.cpp)
target_link_libraries(learner_node coactive_learner_ros)
coactive_bind_loopback(learner_node)
if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_learner_service test/test_learner_service.cpp)
  target_link_libraries(test_learner_service coactive_learner_service coactive_learner_synthetic GTest::gtest_main)
endif()
if(TARGET benchmark::benchmark)
  add_executable(bench_rank_service bench/bench_rank_service.cpp)
  target_link_libraries(bench_rank_service coactive_learner_ros coactive_learner_synthetic benchmark::benchmark)
  add_dependencies(bench_rank_service learner_node)
endif()
install(TARGETS coactive_learner_service coactive_learner_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS learner_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(TARGETS coactive_learner
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
# The shipped feature scales of the tpp_scaled learner (learner.launch loads them; $(find coactive_learner)/config).
install(DIRECTORY config/ DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/config)
