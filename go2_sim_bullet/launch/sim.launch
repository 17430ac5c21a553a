<!-- The Go2 simulator alone: robot_description from the URDF, the sim node (physics,
     locomotion, sensors, clock, odom, tf) and robot_state_publisher for the leg links and
     the sensor frames (lidar_link, camera_link, camera_optical_frame, imu_link). -->
<launch>
  <!-- required: the scenario file (e.g. scenario:=$(rospack find go2_rescue)/scenarios/s1.yaml);
       this package does not depend on go2_rescue -->
  <arg name="scenario"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="spawn_seed" default="-1"/>
  <arg name="auto_recover" default="true"/>
  <arg name="rigid_base" default="false"/>
  <arg name="robot_state_publisher" default="true"/>
  <!-- lockstep:=true loads lockstep_config (the consumers the sim waits for) -->
  <arg name="lockstep" default="false"/>
  <arg name="lockstep_config" default="$(find go2_sim_bullet)/launch/lockstep.yaml"/>
  <arg name="sensors" default="true"/>
  <arg name="seed" default=""/>  <!-- sensor noise/fault seed; empty: the per-sensor defaults -->

  <param name="/use_sim_time" value="true"/>
  <param name="robot_description" textfile="$(find go2_sim_bullet)/urdf/go2.urdf"/>

  <node pkg="go2_sim_bullet" type="sim_node" name="go2_sim" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="spawn_seed" value="$(arg spawn_seed)"/>
    <param name="auto_recover" value="$(arg auto_recover)"/>
    <param name="rigid_base" value="$(arg rigid_base)"/>
    <param name="sensors/enabled" value="$(arg sensors)"/>
    <param if="$(eval arg('seed') != '')" name="seed" value="$(arg seed)" type="int"/>
    <rosparam if="$(arg lockstep)" command="load" file="$(arg lockstep_config)"/>
  </node>

  <node if="$(arg robot_state_publisher)" pkg="robot_state_publisher" type="robot_state_publisher"
        name="robot_state_publisher">
    <!-- the simulator publishes every fixed frame; one source (README, "Node") -->
    <remap from="/tf_static" to="robot_state_publisher/tf_static_unused"/>
    <param name="publish_frequency" value="50.0"/>
  </node>
</launch>
