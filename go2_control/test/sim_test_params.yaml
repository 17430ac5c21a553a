# Sim parameters of the go2_control rostests: no camera (not used, saves CPU), seeded lidar.
camera:
  enabled: false
seed: 5
