# A cluttered corner of a home around the wheelchair-mounted slave (base at the origin, x forward,
# y left, z up; metres). Ten primitives: the scene of the safety benchmark (bench/bench_safety.cpp).
name: kitchen
description: floor, two walls, a table with a cup and a bottle, a shelf, a chair back, a lamp, a door edge
obstacles:
  - {name: floor, type: plane, point: [0, 0, -0.45], normal: [0, 0, 1]}
  - {name: front_wall, type: plane, point: [1.45, 0, 0], normal: [-1, 0, 0]}
  - {name: left_wall, type: plane, point: [0, 1.2, 0], normal: [0, -1, 0]}
  - {name: table, type: box, center: [0.85, 0.1, -0.1], size: [0.6, 0.9, 0.04]}
  - {name: cup, type: capsule, a: [0.7, 0.25, -0.08], b: [0.7, 0.25, 0.02], radius: 0.04}
  - {name: bottle, type: capsule, a: [0.95, -0.2, -0.08], b: [0.95, -0.2, 0.18], radius: 0.035}
  - {name: shelf, type: box, center: [0.6, 1.0, 0.55], size: [0.8, 0.3, 0.03]}
  - {name: chair_back, type: box, center: [0.3, -0.75, 0.2], size: [0.45, 0.05, 0.5], rpy: [0, 0, 0.3]}
  - {name: lamp, type: sphere, center: [0.9, -0.6, 0.8], radius: 0.15}
  - {name: door_edge, type: capsule, a: [1.1, -1.0, -0.45], b: [1.1, -1.0, 1.5], radius: 0.03}
