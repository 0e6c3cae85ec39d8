cmake_minimum_required(VERSION 3.10)
project(coactive_markers)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS
  roscpp coactive_msgs coactive_planner coactive_learner coactive_sim interactive_markers
  geometry_msgs sensor_msgs std_msgs visualization_msgs)
find_package(Eigen3 REQUIRED)
find_package(urdfdom REQUIRED)

# The core links the planner's ROS-free scene library only (see coactive_learner's CMakeLists for the same filter).
set(COACTIVE_SCENE_LIBRARY ${coactive_planner_LIBRARIES})
list(FILTER COACTIVE_SCENE_LIBRARY INCLUDE REGEX "coactive_scene")
if(NOT COACTIVE_SCENE_LIBRARY)
  message(FATAL_ERROR "coactive_planner does not export the coactive_scene library")
endif()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES coactive_markers_core coactive_markers_ros coactive_markers_demo
  CATKIN_DEPENDS roscpp coactive_msgs coactive_planner interactive_markers geometry_msgs sensor_msgs std_msgs
                 visualization_msgs
  DEPENDS EIGEN3
)

# ROS-light core: colour tables, marker construction, feedback parsing, the interaction session, playback.
# Message headers only (visualization_msgs); no roscpp.
add_library(coactive_markers_core src/colors.cpp src/display.cpp src/feedback.cpp src/session.cpp src/animation.cpp)
target_include_directories(coactive_markers_core PUBLIC include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR}
                                                        ${urdfdom_INCLUDE_DIRS})
target_link_libraries(coactive_markers_core PUBLIC ${COACTIVE_SCENE_LIBRARY})
add_dependencies(coactive_markers_core ${catkin_EXPORTED_TARGETS})

# The demo's simulated person (ROS-free): decisions from coactive_sim's simulated expert, nDCG from the learner's
# metrics.
add_library(coactive_markers_demo src/demo_user.cpp)
target_include_directories(coactive_markers_demo PUBLIC include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR})
target_link_libraries(coactive_markers_demo PUBLIC coactive_markers_core ${coactive_sim_LIBRARIES}
  ${coactive_learner_LIBRARIES})
add_dependencies(coactive_markers_demo ${catkin_EXPORTED_TARGETS})

# ROS glue: service clients, parameters, the InteractiveMarkerServer wiring, the demo user's interface actions.
add_library(coactive_markers_ros src/ros/ros_services.cpp src/ros/settings.cpp
  src/ros/marker_server.cpp src/ros/demo_user_ros.cpp)
target_link_libraries(coactive_markers_ros PUBLIC coactive_markers_core coactive_markers_demo ${catkin_LIBRARIES}
  ${urdfdom_LIBRARIES})

add_executable(marker_server_node src/nodes/marker_server_node.cpp)
target_link_libraries(marker_server_node coactive_markers_ros)
add_executable(demo_user_node src/nodes/demo_user_node.cpp)
target_link_libraries(demo_user_node coactive_markers_ros)

if(CATKIN_ENABLE_TESTING)
  # Target names carry the package name: catkin_make builds every package in one CMake project.
  foreach(name display feedback session animation)
    catkin_add_gtest(test_markers_${name} test/test_${name}.cpp WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/test)
    target_link_libraries(test_markers_${name} coactive_markers_core GTest::gtest_main)
  endforeach()
  target_link_libraries(test_markers_animation ${urdfdom_LIBRARIES})
  catkin_add_gtest(test_markers_demo_user test/test_demo_user.cpp)
  target_link_libraries(test_markers_demo_user coactive_markers_demo GTest::gtest_main)
endif()

install(TARGETS coactive_markers_core coactive_markers_ros coactive_markers_demo marker_server_node demo_user_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
