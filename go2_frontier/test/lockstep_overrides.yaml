# frontier_planner_lockstep.test: a cycle every 0.5 s of sim time.
planner_frequency: 2.0
lockstep_input_timeout_s: 0.0  # the test publishes only the map and the status
robot_radius_m: 0.2
