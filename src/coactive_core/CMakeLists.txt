cmake_minimum_required(VERSION 3.10)
project(coactive_core)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(fcl REQUIRED)
find_package(Threads REQUIRED)

# fcl_shapes.h includes FCL's headers, so users of coactive_core_fcl need them (fcl's config names them FCL_*).
set(fcl_INCLUDE_DIRS ${FCL_INCLUDE_DIRS})
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES coactive_core coactive_core_fcl
  DEPENDS EIGEN3 fcl
)

# The model: status, scene, trajectory, task files, the service interface, parallelFor. Eigen and yaml-cpp only.
add_library(coactive_core src/status.cpp src/scene.cpp src/trajectory.cpp src/scene_yaml.cpp src/services.cpp
  src/parallel.cpp)
target_include_directories(coactive_core PUBLIC include ${EIGEN3_INCLUDE_DIR})
target_link_libraries(coactive_core PUBLIC yaml-cpp Threads::Threads)

# The FCL geometry of the model's shapes (the stack's one shape factory).
add_library(coactive_core_fcl src/fcl_shapes.cpp)
target_link_libraries(coactive_core_fcl PUBLIC coactive_core fcl)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_scene test/test_scene.cpp WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/test)
  target_link_libraries(test_scene coactive_core GTest::gtest_main)
  catkin_add_gtest(test_parallel test/test_parallel.cpp)
  target_link_libraries(test_parallel coactive_core GTest::gtest_main)
endif()

install(TARGETS coactive_core coactive_core_fcl
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
