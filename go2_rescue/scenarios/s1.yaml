# S1 — easy sanity check: one storey, 18 x 12 m, an east-west corridor with five rooms,
# one victim, limited clutter (three boxes, one low rubble patch, no distractor).
# Exploring everything is ~60-70 m of walking (350-450 s at 0.3-0.5 m/s with turns).
name: s1
description: "Easy: corridor with five rooms, one lying victim in the north-east room"
seed: 1
time_budget_s: 1000
extent: {min: [0.0, 0.0], max: [18.0, 12.0]}
spawn: {x: 1.0, y: 6.0, yaw: 0.0, xy_perturbation_m: 0.2, yaw_perturbation_rad: 0.1}
walls:
  # outer shell
  - {from: [0, 0], to: [18, 0]}
  - {from: [18, 0], to: [18, 12]}
  - {from: [18, 12], to: [0, 12]}
  - {from: [0, 12], to: [0, 0]}
  # corridor south side (doors at x 2-3, 8-9, 14-15)
  - {from: [0, 5], to: [2, 5]}
  - {from: [3, 5], to: [8, 5]}
  - {from: [9, 5], to: [14, 5]}
  - {from: [15, 5], to: [18, 5]}
  # corridor north side (doors at x 4-5, 13-14)
  - {from: [0, 7], to: [4, 7]}
  - {from: [5, 7], to: [13, 7]}
  - {from: [14, 7], to: [18, 7]}
  # room dividers
  - {from: [6, 0], to: [6, 5]}
  - {from: [12, 0], to: [12, 5]}
  - {from: [9, 7], to: [9, 12]}
boxes:
  - {name: crate_corridor, centre: [7.0, 6.65], size: [0.5, 0.5, 0.5]}
  - {name: table_room_b, centre: [9.5, 2.5], size: [1.2, 0.7, 0.75]}
  - {name: shelf_room_d, centre: [1.0, 9.5], size: [0.4, 2.0, 1.6]}
rubble:
  - {region: {min: [13.0, 1.0], max: [16.5, 3.0]}, density_per_m2: 3.0, max_height_m: 0.04, seed: 11}
victims:
  - {id: 1, name: victim_lying_ne, position: [15.5, 10.0], yaw: 0.4, posture: lying,
     appearance: {body: [0.95, 0.40, 0.05], head: [0.90, 0.66, 0.60]}}
