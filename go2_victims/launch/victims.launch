<!-- The victim node (detector + conservative confirmation tracker) with every parameter
     from config/victims.yaml. lockstep:=true makes it a camera-triggered lockstep consumer
     (the sim's required_consumers needs {name: victims, trigger: camera}). -->
<launch>
  <arg name="lockstep" default="false"/>
  <arg name="config" default="$(find go2_victims)/config/victims.yaml"/>
  <arg name="output" default="screen"/>
  <node pkg="go2_victims" type="victim_node" name="victims" output="$(arg output)" required="true">
    <rosparam command="load" file="$(arg config)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
  </node>
</launch>
