cmake_minimum_required(VERSION 3.10)
project(coactive_proposer)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS roscpp coactive_msgs coactive_ros coactive_planner coactive_learner)
find_package(coactive_core REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES coactive_proposer_ros
  CATKIN_DEPENDS roscpp coactive_msgs coactive_ros coactive_planner coactive_learner coactive_core
)

# Glue and node: the planner core's Planner::propose under the learner's w . phi.
add_library(coactive_proposer_ros src/ros/proposer_ros.cpp)
target_include_directories(coactive_proposer_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(coactive_proposer_ros PUBLIC coactive_planner_server coactive_learner coactive_ros
  ${catkin_LIBRARIES})
add_dependencies(coactive_proposer_ros ${catkin_EXPORTED_TARGETS})
add_executable(proposer_node src/nodes/proposer_node.cpp)
target_link_libraries(proposer_node coactive_proposer_ros)
coactive_bind_loopback(proposer_node)

# Benchmark (make bench): bench_propose lands in devel/lib/coactive_proposer/, where scripts/run_benchmarks.sh finds it.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_propose bench/bench_propose.cpp)
  target_link_libraries(bench_propose coactive_planner_core coactive_learner benchmark::benchmark)
  set_target_properties(bench_propose PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

install(TARGETS coactive_proposer_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS proposer_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
