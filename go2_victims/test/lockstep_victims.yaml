# Lockstep sim for victims_lockstep.test: a scripted controller every step, the victim node
# on every camera frame (320 x 240, default latency); lidar off (not needed here).
real_time_factor: 0.0
lidar: {enabled: false}
lockstep:
  enabled: true
  period_s: 0.02
  timeout_s: 20.0
  startup_timeout_s: 40.0
  required_consumers:
    - {name: controller, period_s: 0.02}
    - {name: victims, trigger: camera}
seed: 7
