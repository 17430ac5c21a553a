<library path="lib/libgo2_control_nodelet">
  <class name="go2_control/ControllerNodelet" type="go2_control::ControllerNodelet" base_class_type="nodelet::Nodelet">
    <description>Shared local controller of the Go2: regulated pure pursuit, swept-footprint stop, recovery; plan -> cmd_vel, controller/status.</description>
  </class>
</library>
