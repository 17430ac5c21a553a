<library path="lib/libgo2_frontier_scorers">
  <class name="go2_frontier/NearestFrontierScorer" type="go2_frontier::NearestFrontierScorer"
         base_class_type="go2_frontier::FrontierScorer">
    <description>Baseline: the frontier with the shortest path from the robot (score = -w_distance D).</description>
  </class>
  <class name="go2_frontier/InformationGainScorer" type="go2_frontier::InformationGainScorer"
         base_class_type="go2_frontier::FrontierScorer">
    <description>Baseline: expected map gain per travel cost (score = w_info I / (D + distance_offset_m)).</description>
  </class>
  <class name="go2_frontier/RiskAwareScorer" type="go2_frontier::RiskAwareScorer"
         base_class_type="go2_frontier::FrontierScorer">
    <description>Baseline: strong penalties on difficult and uncertain terrain, veto above max_difficulty.</description>
  </class>
  <class name="go2_frontier/SituationAwareScorer" type="go2_frontier::SituationAwareScorer"
         base_class_type="go2_frontier::FrontierScorer">
    <description>J(f) = wI I + wO O + wR R - wT T - wD D over normalised features.</description>
  </class>
</library>
