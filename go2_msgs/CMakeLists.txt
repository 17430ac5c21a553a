cmake_minimum_required(VERSION 3.16)
project(go2_msgs)

add_compile_options(-Wall -Wextra)
find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs roscpp)

add_message_files(FILES
  VictimCue.msg VictimCueArray.msg Victim.msg VictimArray.msg
  Frontier.msg FrontierArray.msg ControllerStatus.msg MissionStatus.msg SimStatus.msg)
# Lockstep watermark protocol (go2_sim_bullet/README.md, "Lockstep protocol").
add_message_files(FILES TopicStamp.msg LockstepAck.msg LockstepWatermark.msg)
add_service_files(FILES Reset.srv SaveMap.srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_msgs_roundtrip test/test_msgs_roundtrip.cpp)
  target_include_directories(test_msgs_roundtrip PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_msgs_roundtrip ${catkin_LIBRARIES})
  add_dependencies(test_msgs_roundtrip ${PROJECT_NAME}_generate_messages_cpp)
endif()
