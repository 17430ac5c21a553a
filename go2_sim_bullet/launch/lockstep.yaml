# Lockstep parameters of the sim node (loaded by sim.launch when lockstep:=true).
# Protocol for the consumers: go2_sim_bullet/README.md, "Lockstep".
lockstep:
  enabled: true
  period_s: 0.02           # one step: odom published at every multiple of 0.02 s
  timeout_s: 10.0          # wall clock a step may wait for a consumer
  startup_timeout_s: 60.0  # wall clock for step 0 (consumers starting up)
  exit_on_timeout: true
  required_consumers:
    - {name: controller, period_s: 0.02}   # answers every odom on sim/lockstep_cmd_vel
    # - {name: mapper, trigger: points}    # acks the stamp of every scan it inserted
    # - {name: victims, trigger: camera}   # acks the stamp of every frame it processed
    # - {name: planner, period_s: 1.0}     # acks each planning cycle's sim time
