# Rostest world of go2_control: an open hall with a 1 m wide dead-end corridor; the Go2
# spawns at its end facing the end wall (0.40 m from it: too close to turn in place).
name: dead_end
description: "Dead-end corridor for the controller's escape rostest"
seed: 3
extent: {min: [0.0, 0.0], max: [8.0, 4.0]}
spawn: {x: 7.02, y: 2.0, yaw: 0.0, xy_perturbation_m: 0.0, yaw_perturbation_rad: 0.0}
walls:
  - {from: [0, 0], to: [8, 0]}
  - {from: [8, 0], to: [8, 4]}
  - {from: [8, 4], to: [0, 4]}
  - {from: [0, 4], to: [0, 0]}
  - {from: [4.0, 1.425], to: [7.5, 1.425]}
  - {from: [4.0, 2.575], to: [7.5, 2.575]}
  - {from: [7.5, 1.425], to: [7.5, 2.575]}
