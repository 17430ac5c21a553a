<launch>
  <!-- frontier_planner with the scorer of one method of the study.
       method:=sa|ig|nf|ra (interfaces.md "Methods"); manager:=<nodelet manager>
       loads the nodelet into it, empty runs frontier_planner_node on its own.
       Weights come from `config` (go2_rescue/config/methods.yaml), loaded into
       the planner's private namespace; `planner_config` may add planner params. -->
  <arg name="method" default="sa"/>
  <arg name="manager" default=""/>
  <arg name="config" default="$(find go2_rescue)/config/methods.yaml"/>
  <arg name="planner_config" default=""/>
  <arg name="name" default="frontier_planner"/>
  <arg name="scorer" value="$(eval {'sa': 'go2_frontier/SituationAwareScorer', 'ig': 'go2_frontier/InformationGainScorer', 'nf': 'go2_frontier/NearestFrontierScorer', 'ra': 'go2_frontier/RiskAwareScorer'}[method])"/>

  <node if="$(eval manager == '')" pkg="go2_frontier" type="frontier_planner_node"
        name="$(arg name)" output="screen">
    <rosparam file="$(arg config)" command="load"/>
    <rosparam if="$(eval planner_config != '')" file="$(arg planner_config)" command="load"/>
    <param name="scorer" value="$(arg scorer)"/>
  </node>
  <node unless="$(eval manager == '')" pkg="nodelet" type="nodelet" name="$(arg name)"
        args="load go2_frontier/FrontierPlannerNodelet $(arg manager)" output="screen">
    <rosparam file="$(arg config)" command="load"/>
    <rosparam if="$(eval planner_config != '')" file="$(arg planner_config)" command="load"/>
    <param name="scorer" value="$(arg scorer)"/>
  </node>
</launch>
