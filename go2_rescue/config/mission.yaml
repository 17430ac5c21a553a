# Mission parameters shared by the bring-up launch files and the in-process
# mission runner (rosrun go2_rescue mission_runner). One section per component;
# each section holds that component's private parameters (names as in the
# package READMEs). Scorer weights are in methods.yaml. A section only lists what
# the mission changes; every other parameter keeps its package default:
#   sim:        go2_sim_bullet sim node (readSimNodeConfig; go2_sim_bullet/README.md)
#   mapper:     go2_mapping octomap_server (go2_mapping/config/octomap_server.yaml)
#   planner:    go2_frontier frontier_planner (go2_frontier/config/frontier_planner.yaml,
#               then methods.yaml)
#   controller: go2_control (go2_control/config/controller.yaml)
#   victims:    go2_victims (go2_victims/config/victims.yaml)

supervisor:
  silence_timeout_s: 10.0     # a watched component silent this long (sim s) fails the mission
  explored_confirm_s: 5.0     # exploration_finished must hold this long for EXPLORED
  match_radius_m: 1.0         # a CONFIRMED track within this of a ground-truth victim matches it
  fall_timeout_s: 10.0        # fallen/recovering this long counts as a fall without recovery
  sample_period_s: 1.0        # trajectory and curves
  flip_flop_window: 5         # decisions: a return to a goal abandoned within them is a flip-flop
  same_goal_radius_m: 0.5     # goals closer than this are the same goal (flip-flops)
  standstill_min_move_m: 0.1  # per sample period with a goal in force (ACTIVE or RECOVERING), else standstill
  stalled_max_move_m: 0.02    # ... and stalled: moved less than this
  stalled_max_turn_rad: 0.1   #     and turned less than this (not creeping, not turning)
  end_when_all_confirmed: true  # false: keep exploring after the last victim (benchmarks)

runner:
  lockstep_period_s: 0.02     # the lockstep period (sim/lockstep/period_s in the ROS graph)

# The simulator node (go2_sim_bullet/README.md). Lockstep: who the simulation waits for.
# The planner's period must be 1 / planner/planner_frequency.
sim:
  lockstep:
    period_s: 0.02
    timeout_s: 30.0            # wall clock a step may wait (a loaded machine runs several missions)
    startup_timeout_s: 120.0
    exit_on_timeout: false     # the supervisor ends the mission FAILED, naming the silent consumer
    required_consumers:
      - {name: controller, period_s: 0.02, outputs: [controller/status]}
      - {name: planner, period_s: 1.0}
      - {name: mapper, trigger: points}
      - {name: mapper_coverage, trigger: camera}
      - {name: victims, trigger: camera}
      - {name: supervisor, period_s: 0.02}   # judges every step (acks after it)
