<library path="lib/libgo2_frontier_test_scorer">
  <class name="go2_frontier_test/FarthestFrontierScorer" type="go2_frontier_test::FarthestFrontierScorer"
         base_class_type="go2_frontier::FrontierScorer">
    <description>Test-only third-party scorer: prefers the frontier with the longest path.</description>
  </class>
</library>
