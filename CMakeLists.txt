# Catkin workspace top level: the repository root is the catkin source space,
# so `cmake -S . -B build` configures every package in it.
cmake_minimum_required(VERSION 3.16)
project(go2_rescue_workspace NONE)
if(EXISTS "/usr/share/catkin/cmake/toplevel.cmake")
  include("/usr/share/catkin/cmake/toplevel.cmake")
elseif(EXISTS "/opt/ros/noetic/share/catkin/cmake/toplevel.cmake")
  include("/opt/ros/noetic/share/catkin/cmake/toplevel.cmake")
else()
  message(FATAL_ERROR "catkin not found: run scripts/install_deps.sh (Debian package 'catkin')")
endif()
