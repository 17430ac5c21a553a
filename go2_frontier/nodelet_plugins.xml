<library path="lib/libgo2_frontier_nodelet">
  <class name="go2_frontier/FrontierPlannerNodelet" type="go2_frontier::FrontierPlannerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>frontier_planner: frontiers, features, pluginlib scorer, goal choice and plan.</description>
  </class>
</library>
