cmake_minimum_required(VERSION 3.16)
project(go2_lockstep)

add_compile_options(-Wall -Wextra)
find_package(catkin REQUIRED COMPONENTS roscpp go2_msgs)

catkin_package(
  INCLUDE_DIRS include include_ros
  LIBRARIES go2_lockstep go2_lockstep_ros
  CATKIN_DEPENDS roscpp go2_msgs)

# ROS-free core: Watermark, StampedInbox, OutputLedger, WatermarkBook.
add_library(go2_lockstep src/watermark.cpp)
target_include_directories(go2_lockstep PUBLIC include)
set_target_properties(go2_lockstep PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The consumer's ROS side: watermark subscription, LockstepAck publisher.
add_library(go2_lockstep_ros src/lockstep_client.cpp)
target_include_directories(go2_lockstep_ros PUBLIC include include_ros ${catkin_INCLUDE_DIRS})
target_link_libraries(go2_lockstep_ros go2_lockstep ${catkin_LIBRARIES})
add_dependencies(go2_lockstep_ros ${catkin_EXPORTED_TARGETS})

install(TARGETS go2_lockstep go2_lockstep_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/go2_lockstep/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY include_ros/go2_lockstep_ros/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION}/go2_lockstep_ros)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_go2_lockstep test/test_watermark.cpp)
  target_link_libraries(test_go2_lockstep go2_lockstep)
endif()
