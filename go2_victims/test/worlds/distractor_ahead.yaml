# rostest world: an 8 x 6 m room, the Go2 spawns facing an orange drum (no head) 2.7 m ahead.
name: distractor_ahead
seed: 1
extent: {min: [0, 0], max: [8, 6]}
spawn: {x: 1.0, y: 3.0, yaw: 0.0}
walls:
  - {from: [0, 0], to: [8, 0]}
  - {from: [8, 0], to: [8, 6]}
  - {from: [8, 6], to: [0, 6]}
  - {from: [0, 6], to: [0, 0]}
distractors:
  - {name: orange_drum, position: [4.0, 3.0], shape: cylinder, size: [0.6, 0.6, 0.9]}
