<!-- One rescue mission: the Go2 simulator, OctoMap server, frontier planner (one scorer per
     method), victim node and the shared controller as nodelets of ONE manager (clouds and
     images are never serialised), the mission supervisor, and optionally rviz and a bag.
       roslaunch go2_rescue mission.launch scenario:=FILE method:=sa|ig|nf|ra seed:=N
     s1.launch / s2.launch are thin includes of this file. Parameters: the package defaults
     of each component (its own config/), then go2_rescue/config/mission.yaml (the same file
     the in-process runner reads), then methods.yaml for the scorer weights. -->
<launch>
  <arg name="scenario" doc="scenario YAML (any file, generated ones included)"/>
  <arg name="method" default="sa" doc="sa | ig | nf | ra (or a scorer plugin name)"/>
  <arg name="seed" default="1" doc="mission seed: sensor noise and faults"/>
  <arg name="spawn_seed" default="-1" doc="start perturbation seed; -1 = the scenario's seed"/>
  <arg name="headless" default="false" doc="true: no rviz, no robot_state_publisher"/>
  <arg name="rviz" default="$(eval not headless)"/>
  <arg name="lockstep" default="true" doc="deterministic lockstep (every consumer acks)"/>
  <arg name="rtf" default="$(eval 0 if headless else 1)" doc="real-time factor; 0 = as fast as possible"/>
  <arg name="record" default="false" doc="rosbag of the mission's low-rate topics"/>
  <arg name="bundle" default="true" doc="a mission that does not complete leaves output_dir/bundle/ (docs/mission.md)"/>
  <arg name="keep_evidence" default="false" doc="true: the bundle for a COMPLETED mission too"/>
  <arg name="bundle_window_s" default="60" doc="sim seconds of the bundle's bag (the last ones)"/>
  <arg name="bundle_extra_topics" default="[]" doc="more topics for the bundle's bag, e.g. [victims/cues, tf]"/>
  <arg name="output_dir" default="$(optenv ROS_HOME /tmp)/go2_rescue/last_mission"/>
  <arg name="budget_s" default="-1" doc="time budget [s of sim time]; -1 = the scenario's"/>
  <arg name="config" default="$(find go2_rescue)/config/mission.yaml"/>
  <arg name="methods" default="$(find go2_rescue)/config/methods.yaml"/>
  <arg name="manager" default="mission_manager"/>
  <arg name="worker_threads" default="4" doc="the manager's callback threads (lockstep: the result does not depend on it)"/>
  <arg name="manager_prefix" default="" doc="e.g. 'gdb -batch -ex run -ex bt --args' to debug"/>

  <param name="/use_sim_time" value="true"/>
  <param name="robot_description" textfile="$(find go2_sim_bullet)/urdf/go2.urdf"/>
  <!-- Each component's package defaults into its private namespace, then mission.yaml, whose
       sections are named after the nodes (sim, mapper, planner, controller, victims,
       supervisor): the same layering the in-process runner applies. -->
  <rosparam command="load" ns="mapper" file="$(find go2_mapping)/config/octomap_server.yaml"/>
  <rosparam command="load" ns="planner" file="$(find go2_frontier)/config/frontier_planner.yaml"/>
  <rosparam command="load" ns="planner" file="$(arg methods)"/>
  <rosparam command="load" ns="controller" file="$(find go2_control)/config/controller.yaml"/>
  <rosparam command="load" ns="victims" file="$(find go2_victims)/config/victims.yaml"/>
  <rosparam command="load" file="$(arg config)"/>

  <!-- Runs while roslaunch reads this file, before any node starts: a missing or malformed
       scenario or an unknown method ends the launch here, with the reason on one line. -->
  <param name="mission_check" command="rosrun go2_rescue check_mission --scenario $(arg scenario) --method $(arg method)"/>

  <!-- The manager is required: it ends the launch when the supervisor has written the result
       (or crashes). A component that dies or fails to load stops acknowledging; the
       simulator then reports it on sim/status and the supervisor ends the mission FAILED,
       naming it, with a result file. -->
  <!-- The `nodelet load` clients only wait (their bonds run on steady timers), but under
       use_sim_time each would take /clock at 50 Hz of sim time: about 1 CPU s per S2 mission
       each. Their /clock is remapped to a topic nobody publishes; a remap given to a loader is
       also the nodelet's; no nodelet names /clock but the simulator, which publishes it through
       a handle without its loader's remappings, so all six loaders are off /clock. -->
  <arg name="loader_clock" value="/mission_loaders_unused_clock"/>

  <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"
        required="true" launch-prefix="$(arg manager_prefix)">
    <param name="num_worker_threads" value="$(arg worker_threads)"/>
  </node>

  <node pkg="nodelet" type="nodelet" name="sim" output="screen"
        args="load go2_sim_bullet/SimNodelet $(arg manager)">
    <!-- the simulator publishes /clock whatever its loader's remappings (go2_sim_bullet/README.md) -->
    <remap from="/clock" to="$(arg loader_clock)"/>
    <param name="scenario" value="$(arg scenario)"/>
    <param name="real_time_factor" value="$(arg rtf)"/>
    <param name="spawn_seed" value="$(arg spawn_seed)"/>
    <param name="seed" value="$(arg seed)" type="int"/>
    <param name="lockstep/enabled" value="$(arg lockstep)"/>
  </node>

  <node pkg="nodelet" type="nodelet" name="mapper" output="screen"
        args="load go2_mapping/OctomapServerNodelet $(arg manager)">
    <remap from="/clock" to="$(arg loader_clock)"/>
    <param name="lockstep/enabled" value="$(arg lockstep)"/>
  </node>

  <node pkg="nodelet" type="nodelet" name="planner" output="screen"
        args="load go2_frontier/FrontierPlannerNodelet $(arg manager)">
    <remap from="/clock" to="$(arg loader_clock)"/>
    <param name="scorer" value="$(eval {'sa': 'go2_frontier/SituationAwareScorer', 'ig': 'go2_frontier/InformationGainScorer', 'nf': 'go2_frontier/NearestFrontierScorer', 'ra': 'go2_frontier/RiskAwareScorer'}.get(method, method))"/>
    <param name="lockstep" value="$(arg lockstep)"/>
  </node>

  <node pkg="nodelet" type="nodelet" name="victims" output="screen"
        args="load go2_victims/VictimNodelet $(arg manager)">
    <remap from="/clock" to="$(arg loader_clock)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
  </node>

  <node pkg="nodelet" type="nodelet" name="controller" output="screen"
        args="load go2_control/ControllerNodelet $(arg manager)">
    <remap from="/clock" to="$(arg loader_clock)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
  </node>

  <node pkg="nodelet" type="nodelet" name="supervisor" output="screen"
        args="load go2_rescue/SupervisorNodelet $(arg manager)">
    <remap from="/clock" to="$(arg loader_clock)"/>
    <param name="scenario" value="$(arg scenario)"/>
    <param name="method" value="$(arg method)"/>
    <param name="seed" value="$(arg seed)" type="int"/>
    <param name="spawn_seed" value="$(arg spawn_seed)" type="int"/>
    <param name="budget_s" value="$(arg budget_s)" type="double"/>
    <param name="output_dir" value="$(arg output_dir)"/>
    <param name="lockstep/enabled" value="$(arg lockstep)"/>
    <param name="rtf" value="$(arg rtf)" type="double"/>
    <param if="$(arg bundle)" name="bundle/service" value="mission_evidence/write_bundle"/>
    <param name="bundle/keep_evidence" value="$(arg keep_evidence)"/>
  </node>

  <!-- The failure bundle (issue 14): keeps the last bundle_window_s of the low-rate topics
       and every WARN+ log line, and writes output_dir/bundle/ when the supervisor asks (a
       mission that did not complete, or any with keep_evidence). Not a lockstep consumer;
       publishes nothing the mission reads. Required: a bad parameter ends the launch. -->
  <node if="$(arg bundle)" pkg="go2_rescue" type="mission_evidence" name="mission_evidence" output="screen"
        required="true">
    <param name="output_dir" value="$(arg output_dir)"/>
    <param name="scenario" value="$(arg scenario)"/>
    <param name="window_s" value="$(arg bundle_window_s)" type="double"/>
    <rosparam param="extra_topics" subst_value="true">$(arg bundle_extra_topics)</rosparam>
  </node>

  <group if="$(arg rviz)">
    <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
      <!-- the simulator publishes every fixed frame: one source, so rviz runs are headless runs -->
      <remap from="/tf_static" to="robot_state_publisher/tf_static_unused"/>
      <param name="publish_frequency" value="20.0"/>
    </node>
    <node pkg="rviz" type="rviz" name="rviz" args="-d $(find go2_rescue)/rviz/mission.rviz"/>
  </group>

  <node if="$(arg record)" pkg="rosbag" type="record" name="mission_bag"
        args="-O $(arg output_dir)/mission.bag odom plan frontiers controller/status mission/status victims/tracks victims/cues sim/status tf tf_static"/>
</launch>
