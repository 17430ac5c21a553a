<library path="lib/libgo2_rescue_test_nodelets">
  <class name="go2_rescue_test/CueRelay" type="go2_rescue_test::CueRelay"
         base_class_type="nodelet::Nodelet">
    <description>Test fixture: republishes go2_msgs/VictimCueArray from "in" on "out".</description>
  </class>
</library>
