# frontier_planner.test: faster cycles and a smaller robot than the defaults
# (loaded as planner_config, after config/frontier_planner.yaml).
planner_frequency: 5.0
finished_after_cycles: 1
robot_radius_m: 0.2
