# A closed 6 x 4 m box room for the go2_mapping gtests (test_fast_insert, test_projection):
# the inner faces of its 0.2 m thick, 2 m high walls lie at x = 0, x = 6, y = 0 and y = 4,
# the floor is the ground plane z = 0; nothing else. Loaded with go2_sim_bullet's
# ScenarioLoader (format: go2_rescue/scenarios/README.md) and scanned with its LidarModel.
name: box_room
description: "go2_mapping test room: four walls, inner faces at x 0 and 6, y 0 and 4"
seed: 1
extent: {min: [-0.2, -0.2], max: [6.2, 4.2]}
spawn: {x: 3.0, y: 2.0, yaw: 0.0}
walls:
  # Centre lines 0.1 m outside the inner faces; a wall box is length + thickness long,
  # so the corners are closed.
  - {name: south, from: [-0.1, -0.1], to: [6.1, -0.1], thickness: 0.2, height: 2.0}
  - {name: north, from: [-0.1, 4.1], to: [6.1, 4.1], thickness: 0.2, height: 2.0}
  - {name: west, from: [-0.1, -0.1], to: [-0.1, 4.1], thickness: 0.2, height: 2.0}
  - {name: east, from: [6.1, -0.1], to: [6.1, 4.1], thickness: 0.2, height: 2.0}
