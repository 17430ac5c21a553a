cmake_minimum_required(VERSION 3.16)
project(go2_frontier)

add_compile_options(-Wall -Wextra)
find_package(catkin REQUIRED)
catkin_package()
