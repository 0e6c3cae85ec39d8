cmake_minimum_required(VERSION 3.10)
project(coactive_markers)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS
  roscpp coactive_msgs coactive_ros interactive_markers geometry_msgs sensor_msgs std_msgs visualization_msgs tf2_ros
  tf2_eigen)
find_package(coactive_core REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(urdfdom REQUIRED)

# The interface only serves markers: it needs the model (coactive_core) and the thin ROS layer (coactive_ros), never
# the planner, the learner or the simulation (test_layering checks the manifest).
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES coactive_markers_core coactive_markers_ros
  CATKIN_DEPENDS roscpp coactive_msgs coactive_ros interactive_markers geometry_msgs sensor_msgs std_msgs
                 visualization_msgs tf2_ros tf2_eigen
  DEPENDS EIGEN3 urdfdom
)

# ROS-light core: colour tables, marker construction, feedback parsing, the interaction session, playback.
# Message headers only (visualization_msgs); no roscpp.
add_library(coactive_markers_core src/colors.cpp src/display.cpp src/feedback.cpp src/session.cpp src/animation.cpp)
target_include_directories(coactive_markers_core PUBLIC include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR}
                                                        ${urdfdom_INCLUDE_DIRS})
target_link_libraries(coactive_markers_core PUBLIC coactive_core)
add_dependencies(coactive_markers_core ${catkin_EXPORTED_TARGETS})

# ROS glue: parameters, the InteractiveMarkerServer wiring, run-time scenes through TF and /joint_states (the service
# client is coactive_ros's).
add_library(coactive_markers_ros src/ros/settings.cpp src/ros/feedback_intake.cpp src/ros/robot_link.cpp
  src/ros/scene_input.cpp src/ros/marker_server.cpp)
target_link_libraries(coactive_markers_ros PUBLIC coactive_markers_core coactive_ros ${catkin_LIBRARIES}
  ${urdfdom_LIBRARIES})

add_executable(marker_server_node src/nodes/marker_server_node.cpp)
target_link_libraries(marker_server_node coactive_markers_ros)
coactive_bind_loopback(marker_server_node)

if(CATKIN_ENABLE_TESTING)
  # Target names carry the package name: catkin_make builds every package in one CMake project.
  foreach(name display feedback session animation)
    catkin_add_gtest(test_markers_${name} test/test_${name}.cpp WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/test)
    target_link_libraries(test_markers_${name} coactive_markers_core GTest::gtest_main)
  endforeach()
  target_link_libraries(test_markers_animation ${urdfdom_LIBRARIES})
  # The pure steps of run-time scenes (no master needed).
  catkin_add_gtest(test_markers_scene_input test/test_scene_input.cpp)
  target_link_libraries(test_markers_scene_input coactive_markers_ros GTest::gtest_main)
endif()

install(TARGETS coactive_markers_core coactive_markers_ros marker_server_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
