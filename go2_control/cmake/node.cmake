# Thin ROS layer: ControllerRos (all ROS code), the nodelet, and a node that only loads it.
add_library(go2_control_nodelet src/controller_ros.cpp src/controller_nodelet.cpp)
target_include_directories(go2_control_nodelet PRIVATE src)
target_include_directories(go2_control_nodelet SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(go2_control_nodelet go2_control_core go2_params_ros ${catkin_LIBRARIES})
add_dependencies(go2_control_nodelet ${catkin_EXPORTED_TARGETS})

add_executable(controller_node src/controller_node.cpp)
target_include_directories(controller_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(controller_node ${catkin_LIBRARIES})

install(TARGETS go2_control_nodelet
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS controller_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES controller_nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
