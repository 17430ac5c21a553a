<!-- The shared local controller: plan + odom + tf + points (+ projected_map, terrain_map)
     -> cmd_vel (or sim/lockstep_cmd_vel with lockstep:=true) and controller/status.
     Every parameter and its default: config/controller.yaml. -->
<launch>
  <arg name="lockstep" default="false"/>
  <arg name="config" default="$(find go2_control)/config/controller.yaml"/>
  <arg name="max_speed_mps" default=""/>  <!-- mission speed cap override; empty: the config's -->
  <arg name="name" default="controller"/>
  <!-- lockstep: how long the first command waits for publishers of plan and maps (0: not) -->
  <arg name="input_timeout_s" default="10.0"/>

  <node pkg="go2_control" type="controller_node" name="$(arg name)" output="screen" required="true">
    <rosparam command="load" file="$(arg config)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="lockstep_input_timeout_s" value="$(arg input_timeout_s)" type="double"/>
    <param if="$(eval arg('max_speed_mps') != '')" name="max_speed_mps" value="$(arg max_speed_mps)" type="double"/>
  </node>
</launch>
