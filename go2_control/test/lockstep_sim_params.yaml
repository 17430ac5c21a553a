# Lockstep sim of the go2_control rostests: the controller answers every step; the test
# ("tester") holds step 0 until its plan publisher is connected.
real_time_factor: 0.0
camera:
  enabled: false
seed: 5
lockstep:
  enabled: true
  period_s: 0.02
  timeout_s: 20.0
  startup_timeout_s: 60.0
  required_consumers:
    - {name: controller, period_s: 0.02}
    - {name: tester, period_s: 1000.0}
