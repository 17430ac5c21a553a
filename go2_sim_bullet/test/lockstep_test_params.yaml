# Lockstep sim for the rostests: controller every step, mapper on every scan; lidar noise
# on (seeded), camera off to keep the test short.
real_time_factor: 0.0
lockstep:
  enabled: true
  period_s: 0.02
  timeout_s: 10.0
  startup_timeout_s: 30.0
  required_consumers:
    - {name: controller, period_s: 0.02}
    - {name: mapper, trigger: points}
camera:
  enabled: false
seed: 7
