cmake_minimum_required(VERSION 3.10)
project(coactive_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation geometry_msgs shape_msgs std_msgs trajectory_msgs)

add_message_files(DIRECTORY msg)
add_service_files(DIRECTORY srv)
generate_messages(DEPENDENCIES geometry_msgs shape_msgs std_msgs trajectory_msgs)

catkin_package(CATKIN_DEPENDS geometry_msgs message_runtime shape_msgs std_msgs trajectory_msgs)
