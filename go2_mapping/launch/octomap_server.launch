<launch>
  <!-- go2_mapping octomap_server. manager:="" runs the standalone node, otherwise the
       nodelet go2_mapping/OctomapServerNodelet is loaded into that manager.
       Topics are relative: push the include into the robot's namespace. -->
  <arg name="manager" default=""/>
  <arg name="config" default="$(find go2_mapping)/config/octomap_server.yaml"/>
  <node if="$(eval manager == '')" pkg="go2_mapping" type="octomap_server_node"
        name="octomap_server" output="screen">
    <rosparam command="load" file="$(arg config)"/>
  </node>
  <node unless="$(eval manager == '')" pkg="nodelet" type="nodelet" name="octomap_server"
        args="load go2_mapping/OctomapServerNodelet $(arg manager)" output="screen">
    <rosparam command="load" file="$(arg config)"/>
  </node>
</launch>
