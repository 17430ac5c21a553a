<launch>
  <!-- frontier_planner with the scorer of one method of the study.
       method:=sa|ig|nf|ra (interfaces.md "Methods"); manager:=<nodelet manager>
       loads the nodelet into it, empty runs frontier_planner_node on its own.
       Defaults: this package's config/frontier_planner.yaml (every parameter and
       default weights); `config` (e.g. go2_rescue/config/methods.yaml, loaded by
       the bring-up) and `planner_config` are loaded on top when given.
       lockstep:=true makes it the periodic lockstep consumer "planner". -->
  <arg name="method" default="sa"/>
  <arg name="manager" default=""/>
  <arg name="defaults" default="$(find go2_frontier)/config/frontier_planner.yaml"/>
  <arg name="config" default=""/>
  <arg name="planner_config" default=""/>
  <arg name="lockstep" default="false"/>
  <arg name="name" default="frontier_planner"/>
  <arg name="scorer" value="$(eval {'sa': 'go2_frontier/SituationAwareScorer', 'ig': 'go2_frontier/InformationGainScorer', 'nf': 'go2_frontier/NearestFrontierScorer', 'ra': 'go2_frontier/RiskAwareScorer'}[method])"/>

  <node if="$(eval manager == '')" pkg="go2_frontier" type="frontier_planner_node"
        name="$(arg name)" output="screen">
    <rosparam file="$(arg defaults)" command="load"/>
    <rosparam if="$(eval config != '')" file="$(arg config)" command="load"/>
    <rosparam if="$(eval planner_config != '')" file="$(arg planner_config)" command="load"/>
    <param name="scorer" value="$(arg scorer)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
  </node>
  <node unless="$(eval manager == '')" pkg="nodelet" type="nodelet" name="$(arg name)"
        args="load go2_frontier/FrontierPlannerNodelet $(arg manager)" output="screen">
    <rosparam file="$(arg defaults)" command="load"/>
    <rosparam if="$(eval config != '')" file="$(arg config)" command="load"/>
    <rosparam if="$(eval planner_config != '')" file="$(arg planner_config)" command="load"/>
    <param name="scorer" value="$(arg scorer)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
  </node>
</launch>
