# rostest world: an 8 x 6 m room, the Go2 spawns facing a sitting victim 3 m ahead.
name: victim_ahead
seed: 1
extent: {min: [0, 0], max: [8, 6]}
spawn: {x: 1.0, y: 3.0, yaw: 0.0}
walls:
  - {from: [0, 0], to: [8, 0]}
  - {from: [8, 0], to: [8, 6]}
  - {from: [8, 6], to: [0, 6]}
  - {from: [0, 6], to: [0, 0]}
victims:
  - {id: 1, name: victim_sitting, position: [4.3, 3.0], yaw: 3.14, posture: sitting,
     appearance: {body: [0.95, 0.40, 0.05], head: [0.76, 0.52, 0.40]}}
