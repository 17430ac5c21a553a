<library path="lib/libgo2_rescue_supervisor">
  <class name="go2_rescue/SupervisorNodelet" type="go2_rescue::SupervisorNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Mission supervisor: outcome, metrics, mission/status and the result file.</description>
  </class>
</library>
