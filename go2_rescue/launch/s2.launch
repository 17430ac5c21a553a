<!-- S2: cluttered, branching building, two victims. roslaunch go2_rescue s2.launch method:=sa -->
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
    <arg name="scenario" value="$(find go2_rescue)/scenarios/s2.yaml"/>
  </include>
</launch>
