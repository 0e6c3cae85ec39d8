cmake_minimum_required(VERSION 3.10)
project(coactive_tests)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS roscpp coactive_msgs coactive_planner coactive_learner)
catkin_package()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)

  add_library(coactive_tests_support STATIC src/support.cpp)
  target_include_directories(coactive_tests_support PUBLIC include ${catkin_INCLUDE_DIRS})
  target_link_libraries(coactive_tests_support PUBLIC ${catkin_LIBRARIES})
  add_dependencies(coactive_tests_support ${catkin_EXPORTED_TARGETS})

  # learner_node: killed and respawned under a feedback stream, concurrent clients, bad input.
  foreach(name learner_crash_restart learner_concurrency learner_bad_input)
    add_rostest_gtest(test_${name} test/${name}.test test/${name}.cpp)
    target_link_libraries(test_${name} coactive_tests_support GTest::gtest)
  endforeach()

  # planner_node and learner_node together: sample -> rank -> feedback -> rank.
  add_rostest_gtest(test_planner_learner_loop test/planner_learner_loop.test test/planner_learner_loop.cpp)
  target_link_libraries(test_planner_learner_loop coactive_tests_support GTest::gtest)

  roslaunch_add_file_check(${CMAKE_CURRENT_SOURCE_DIR}/../launch/learner.launch)
endif()
