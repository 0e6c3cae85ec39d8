cmake_minimum_required(VERSION 3.10)
project(coactive_ros)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS coactive_msgs roscpp xmlrpcpp geometry_msgs trajectory_msgs)
find_package(coactive_core REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES coactive_ros
  CATKIN_DEPENDS coactive_core coactive_msgs roscpp xmlrpcpp geometry_msgs trajectory_msgs
  CFG_EXTRAS coactive_ros-extras.cmake
)

# Conversions, parameter readers, the service client. Links the model (coactive_core, a target of the same
# catkin_make tree) and roscpp, never the FCL geometry or a planner.
add_library(coactive_ros src/conversions.cpp src/ros_params.cpp src/service_client.cpp src/bounded_service.cpp)
target_include_directories(coactive_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(coactive_ros PUBLIC coactive_core ${catkin_LIBRARIES})
add_dependencies(coactive_ros ${catkin_EXPORTED_TARGETS})

# Loopback-only binding (src/loopback_bind.cpp): an object library the nodes link in (coactive_bind_loopback(),
# cmake/coactive_ros-extras.cmake.in) and the same code as a library to preload (scripts/loopback_only).
add_library(coactive_loopback_bind OBJECT src/loopback_bind.cpp)
set_target_properties(coactive_loopback_bind PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(coactive_loopback_preload SHARED src/loopback_bind.cpp)
target_link_libraries(coactive_loopback_preload ${CMAKE_DL_LIBS})
set_target_properties(coactive_loopback_preload PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/lib)

install(TARGETS coactive_loopback_preload LIBRARY DESTINATION ${CATKIN_GLOBAL_LIB_DESTINATION})
install(PROGRAMS scripts/loopback_only DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
# Also where the launch files find it, $(find coactive_ros)/scripts, in the install space too.
install(PROGRAMS scripts/loopback_only DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/scripts)
install(FILES src/loopback_bind.cpp DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/src)
install(TARGETS coactive_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
