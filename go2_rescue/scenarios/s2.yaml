# S2 — branching building, 28 x 20 m: an east-west and a north-south corridor cross in the
# middle; eleven rooms, two of them reachable only through another room, two corridor dead
# ends, strong clutter (boxes, pillars, three rubble patches <= 5 cm) and two victim-coloured
# distractors. Two victims: one lying in the far north-west room chain, one sitting in the
# south-east back room. Covering it takes ~80-90 m of walking (450-600 s).
name: s2
description: "Hard: crossing corridors, room chains and dead ends, two victims, strong clutter"
seed: 2
time_budget_s: 1000
extent: {min: [0.0, 0.0], max: [28.0, 20.0]}
spawn: {x: 1.0, y: 10.0, yaw: 0.0, xy_perturbation_m: 0.2, yaw_perturbation_rad: 0.1}
walls:
  # outer shell
  - {from: [0, 0], to: [28, 0]}
  - {from: [28, 0], to: [28, 20]}
  - {from: [28, 20], to: [0, 20]}
  - {from: [0, 20], to: [0, 0]}
  # east-west corridor y 9..11: south side (doors x 3-4, 9-10 | 19-20, 25-26)
  - {from: [0, 9], to: [3, 9]}
  - {from: [4, 9], to: [9, 9]}
  - {from: [10, 9], to: [13, 9]}
  - {from: [15, 9], to: [19, 9]}
  - {from: [20, 9], to: [25, 9]}
  - {from: [26, 9], to: [28, 9]}
  # north side (door x 8-9 | 17-18, 23-24)
  - {from: [0, 11], to: [8, 11]}
  - {from: [9, 11], to: [13, 11]}
  - {from: [15, 11], to: [17, 11]}
  - {from: [18, 11], to: [23, 11]}
  - {from: [24, 11], to: [28, 11]}
  # north-south corridor x 13..15 (door into the south-west room at y 4-5, into the
  # north-east upper room at y 16-17); both ends are dead ends
  - {from: [13, 0], to: [13, 4]}
  - {from: [13, 5], to: [13, 9]}
  - {from: [13, 11], to: [13, 20]}
  - {from: [15, 0], to: [15, 9]}
  - {from: [15, 11], to: [15, 16]}
  - {from: [15, 17], to: [15, 20]}
  # south-west: two rooms joined by a door at y 2-3
  - {from: [6.5, 0], to: [6.5, 2]}
  - {from: [6.5, 3], to: [6.5, 9]}
  # south-east: back room behind a door at x 22-23
  - {from: [15, 4.5], to: [22, 4.5]}
  - {from: [23, 4.5], to: [28, 4.5]}
  # north-west: the west room is reached only through the east one (door y 15-16)
  - {from: [6.5, 11], to: [6.5, 15]}
  - {from: [6.5, 16], to: [6.5, 20]}
  # north-east: upper room behind a door at x 21-22
  - {from: [15, 15.5], to: [21, 15.5]}
  - {from: [22, 15.5], to: [28, 15.5]}
boxes:
  - {name: crate_corridor_w, centre: [5.0, 10.45], size: [0.8, 0.8, 0.8]}
  - {name: crate_corridor_e, centre: [23.0, 9.55], size: [0.9, 0.8, 0.7]}
  - {name: cabinet_sw, centre: [4.5, 6.0], size: [1.0, 1.5, 1.0]}
  - {name: crates_sw_b, centre: [11.5, 2.0], size: [1.2, 1.5, 0.9]}
  - {name: desk_se, centre: [17.0, 7.0], size: [1.5, 1.0, 0.75]}
  - {name: lockers_se, centre: [24.0, 6.5], size: [1.0, 2.0, 1.8]}
  - {name: boxes_se_back, centre: [18.0, 2.0], size: [1.2, 1.2, 0.8]}
  - {name: table_nw_b, centre: [10.0, 14.0], size: [2.0, 1.0, 0.75]}
  - {name: cupboard_nw_b, centre: [8.0, 18.5], size: [1.0, 1.0, 1.5]}
  - {name: fallen_shelf_nw_a, centre: [2.5, 13.5], yaw: 0.6, size: [2.0, 0.5, 0.6]}
  - {name: shelf_ne_upper, centre: [18.0, 18.8], size: [2.0, 0.6, 1.8]}
  - {name: sofa_ne_lower, centre: [26.0, 13.0], size: [0.9, 2.0, 0.8]}
cylinders:
  - {name: pillar_w, centre: [10.0, 10.0], radius: 0.2, height: 3.0}
  - {name: pillar_e, centre: [20.5, 10.0], radius: 0.2, height: 3.0}
  - {name: drum_ns, centre: [14.0, 6.5], radius: 0.3, height: 0.9}
rubble:
  - {region: {min: [17.5, 9.2], max: [22.0, 10.8]}, density_per_m2: 6.0, max_height_m: 0.05, seed: 21}
  - {region: {min: [8.0, 5.0], max: [12.0, 8.0]}, density_per_m2: 8.0, max_height_m: 0.05, seed: 22}
  - {region: {min: [16.0, 12.0], max: [27.0, 14.5]}, density_per_m2: 4.0, max_height_m: 0.04, seed: 23}
victims:
  - {id: 1, name: victim_lying_nw, position: [3.0, 17.5], yaw: 1.2, posture: lying,
     appearance: {body: [0.95, 0.40, 0.05], head: [0.76, 0.52, 0.40]}}
  - {id: 2, name: victim_sitting_se, position: [26.0, 2.0], yaw: 2.5, posture: sitting,
     appearance: {body: [0.95, 0.40, 0.05], head: [0.45, 0.30, 0.22]}}
distractors:
  - {name: orange_drum_ne, position: [25.0, 18.0], shape: cylinder, size: [0.6, 0.6, 0.9]}
  - {name: orange_tarp_sw, position: [2.0, 2.0], shape: box, size: [1.4, 0.9, 0.3]}
