<!-- S1: easy indoor scenario, one victim. roslaunch go2_rescue s1.launch method:=sa -->
<launch>
  <arg name="method" default="sa"/>
  <arg name="seed" default="1"/>
  <arg name="spawn_seed" default="-1"/>
  <arg name="headless" default="false"/>
  <arg name="lockstep" default="true"/>
  <arg name="rtf" default="0"/>
  <arg name="record" default="false"/>
  <arg name="output_dir" default="$(optenv ROS_HOME /tmp)/go2_rescue/last_mission"/>
  <arg name="budget_s" default="-1"/>
  <include file="$(find go2_rescue)/launch/mission.launch" pass_all_args="true">
    <arg name="scenario" value="$(find go2_rescue)/scenarios/s1.yaml"/>
  </include>
</launch>
