# frontier_planner_lockstep.test: a cycle every 0.5 s of sim time.
planner_frequency: 2.0
robot_radius_m: 0.2
