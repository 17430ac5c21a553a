<library path="lib/libgo2_sim_nodelet">
  <class name="go2_sim_bullet/SimNodelet" type="go2_sim_bullet::SimNodelet" base_class_type="nodelet::Nodelet">
    <description>Go2 Bullet simulator: physics, trot locomotion, /clock, joint_states, odom, tf, status, ground truth.</description>
  </class>
</library>
