# Lockstep sim for the rostests: controller every step, mapper on every scan, victims on
# every camera frame; lidar noise on (seeded), a small camera (async, default latency).
real_time_factor: 0.0
lockstep:
  enabled: true
  period_s: 0.02
  timeout_s: 10.0
  startup_timeout_s: 30.0
  required_consumers:
    - {name: controller, period_s: 0.02}
    - {name: mapper, trigger: points}
    - {name: victims, trigger: camera}
camera:
  width: 80
  height: 60
seed: 7
