cmake_minimum_required(VERSION 3.10)
project(coactive_tests)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS roscpp coactive_msgs coactive_ros coactive_planner coactive_learner control_msgs)
catkin_package()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)

  add_library(coactive_tests_support STATIC src/support.cpp)
  target_include_directories(coactive_tests_support PUBLIC include ${catkin_INCLUDE_DIRS})
  target_link_libraries(coactive_tests_support PUBLIC ${catkin_LIBRARIES})
  add_dependencies(coactive_tests_support ${catkin_EXPORTED_TARGETS})

  # The bundled control_msgs (src/control_msgs) against upstream's MD5 sums (no roscore).
  catkin_add_gtest(test_control_msgs_md5 test/control_msgs_md5.cpp)
  target_include_directories(test_control_msgs_md5 PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_control_msgs_md5 ${catkin_LIBRARIES} GTest::gtest_main)
  add_dependencies(test_control_msgs_md5 ${catkin_EXPORTED_TARGETS})

  # learner_node: killed and respawned under a feedback stream, concurrent clients, bad input, the tpp_scaled rule.
  foreach(name learner_crash_restart learner_concurrency learner_bad_input learner_scaled)
    add_rostest_gtest(test_${name} test/${name}.test test/${name}.cpp)
    target_link_libraries(test_${name} coactive_tests_support GTest::gtest)
  endforeach()

  # learner_node on damaged stores (started, killed and restarted by the test itself) and coactive_store_tool.
  add_rostest_gtest(test_learner_store_damage test/learner_store_damage.test test/learner_store_damage.cpp)
  target_link_libraries(test_learner_store_damage coactive_tests_support GTest::gtest)
  target_compile_definitions(test_learner_store_damage
    PRIVATE COACTIVE_LEARNER_BIN_DIR="${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_LIB_DESTINATION}/coactive_learner")

  # planner_node and learner_node together: sample -> rank -> feedback -> rank.
  add_rostest_gtest(test_planner_learner_loop test/planner_learner_loop.test test/planner_learner_loop.cpp)
  target_link_libraries(test_planner_learner_loop coactive_tests_support GTest::gtest)

endif()

# ---------------------------------------------------------------------------------------------------------------
# The people-in-the-loop interfaces (python rostests): the marker server on raw Rviz feedback, the simulated Baxter's
# zero-G, real Rviz rendering offscreen, the headless demo; and a roslaunch check of every launch file in launch/.
# Launch files include each other through $(dirname), which roslaunch normalises lexically, so they are reached
# through the repository's real path (catkin_ws/src/coactive_tests is a symlink).
if(CATKIN_ENABLE_TESTING)
  get_filename_component(COACTIVE_TESTS_REAL_DIR "${CMAKE_CURRENT_SOURCE_DIR}" REALPATH)
  get_filename_component(COACTIVE_REPO_REAL_DIR "${COACTIVE_TESTS_REAL_DIR}" DIRECTORY)
  foreach(name markers_feedback baxter_zero_g rviz_render oversized_requests planner_meshes own_robot python_api executor
               scene_frames zero_g_recorder proposer)
    add_rostest(test/${name}.test)
  endforeach()
  add_rostest(test/demo_headless.test)
  add_rostest(test/user_study.test)
  add_rostest(test/install_space.test ARGS build_dir:=${CMAKE_BINARY_DIR})
  # roslaunch_add_file_check needs the file inside a package; check_launch_files.py runs the same check
  # (roslaunch.rlutil.check_roslaunch) on the real paths.
  # Every launch file of the repository, so a new one cannot go unchecked.
  file(GLOB COACTIVE_CHECKED_LAUNCH_FILES CONFIGURE_DEPENDS ${COACTIVE_REPO_REAL_DIR}/launch/*.launch)
  string(REPLACE ";" " " COACTIVE_CHECKED_LAUNCH_FILES "${COACTIVE_CHECKED_LAUNCH_FILES}")
  set(COACTIVE_LAUNCH_CHECK_XML ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/launch-check_all_launch_files.xml)
  catkin_run_tests_target("launch-check" "all_launch_files" "launch-check_all_launch_files.xml"
    COMMAND "/usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/check_launch_files.py -o ${COACTIVE_LAUNCH_CHECK_XML} ${COACTIVE_CHECKED_LAUNCH_FILES}")
  # The package layers (manifests, CMakeLists, what the built nodes load) and the function-length limit of src/.
  set(COACTIVE_LAYERING_XML ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/layering-check.xml)
  catkin_run_tests_target("layering" "check" "layering-check.xml"
    COMMAND "/usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/check_layering.py --repo ${COACTIVE_REPO_REAL_DIR} --devel ${CATKIN_DEVEL_PREFIX} -o ${COACTIVE_LAYERING_XML}")
  set(COACTIVE_FUNCTIONS_XML ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/function_length-check.xml)
  catkin_run_tests_target("function_length" "check" "function_length-check.xml"
    COMMAND "/usr/bin/python3 ${COACTIVE_REPO_REAL_DIR}/scripts/check_function_length.py --junit ${COACTIVE_FUNCTIONS_XML} ${COACTIVE_REPO_REAL_DIR}/src")
  # No port of the grocery setup is reachable through a non-loopback address (README, "Network exposure").
  set(COACTIVE_EXPOSURE_XML ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/rosunit-network_exposure.xml)
  catkin_run_tests_target("rosunit" "network_exposure" "rosunit-network_exposure.xml"
    COMMAND "/usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/network_exposure_test.py --repo ${COACTIVE_REPO_REAL_DIR} --gtest_output=xml:${COACTIVE_EXPOSURE_XML}")
  # The dependency audit itself (scripts/audit_deps.py, which make test runs before building).
  set(COACTIVE_AUDIT_XML ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/rosunit-dependency_audit.xml)
  catkin_run_tests_target("rosunit" "dependency_audit" "rosunit-dependency_audit.xml"
    COMMAND "/usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/test_dep_audit.py --gtest_output=xml:${COACTIVE_AUDIT_XML}")
endif()
