cmake_minimum_required(VERSION 3.10)
project(coactive_bringup)

find_package(catkin REQUIRED)
# The `coactive` Python package (src/coactive: task files as Scene messages, planner and learner clients).
catkin_python_setup()
catkin_package()

# launch/, urdf/, rviz/ and tasks/ are links to the repository's top-level folders (where they stay); the install
# space gets real copies, read through the links' targets.
foreach(folder launch urdf rviz tasks)
  get_filename_component(real_folder "${CMAKE_CURRENT_SOURCE_DIR}/${folder}" REALPATH)
  install(DIRECTORY ${real_folder}/ DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/${folder})
endforeach()
catkin_install_python(PROGRAMS scripts/coactive_example.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
