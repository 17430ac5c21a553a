cmake_minimum_required(VERSION 3.16)
project(go2_params)

add_compile_options(-Wall -Wextra)
find_package(catkin REQUIRED COMPONENTS roscpp)
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAMLCPP REQUIRED yaml-cpp)

catkin_package(
  INCLUDE_DIRS include include_ros
  LIBRARIES go2_params go2_params_ros
  CATKIN_DEPENDS roscpp
  DEPENDS YAMLCPP)

# ROS-free core: ParamSource, YamlParamSource, validation helpers.
add_library(go2_params src/param_source.cpp src/yaml_param_source.cpp src/package_path.cpp)
target_include_directories(go2_params PUBLIC include ${YAMLCPP_INCLUDE_DIRS})
target_link_libraries(go2_params ${YAMLCPP_LIBRARIES})
set_target_properties(go2_params PROPERTIES POSITION_INDEPENDENT_CODE ON)

# ParamSource over a ros::NodeHandle.
add_library(go2_params_ros src/ros_param_source.cpp)
target_include_directories(go2_params_ros PUBLIC include include_ros ${catkin_INCLUDE_DIRS})
target_link_libraries(go2_params_ros go2_params ${catkin_LIBRARIES})

install(TARGETS go2_params go2_params_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/go2_params/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY include_ros/go2_params_ros/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION}/go2_params_ros)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_go2_params test/test_param_source.cpp)
  target_link_libraries(test_go2_params go2_params ${GTEST_MAIN_LIBRARIES})
endif()
