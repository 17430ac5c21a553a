<!-- The Go2 simulator alone: robot_description from the URDF, the sim node (physics,
     locomotion, clock, odom, tf) and robot_state_publisher for the leg links. -->
<launch>
  <arg name="scenario" default="$(find go2_rescue)/scenarios/s1.yaml"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="spawn_seed" default="-1"/>
  <arg name="auto_recover" default="true"/>
  <arg name="rigid_base" default="false"/>
  <arg name="robot_state_publisher" default="true"/>

  <param name="/use_sim_time" value="true"/>
  <param name="robot_description" textfile="$(find go2_sim_bullet)/urdf/go2.urdf"/>

  <node pkg="go2_sim_bullet" type="sim_node" name="go2_sim" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="spawn_seed" value="$(arg spawn_seed)"/>
    <param name="auto_recover" value="$(arg auto_recover)"/>
    <param name="rigid_base" value="$(arg rigid_base)"/>
  </node>

  <node if="$(arg robot_state_publisher)" pkg="robot_state_publisher" type="robot_state_publisher"
        name="robot_state_publisher">
    <param name="publish_frequency" value="50.0"/>
  </node>
</launch>
