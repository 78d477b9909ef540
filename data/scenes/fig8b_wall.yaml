# Placeholder, replaced below once the kite path is known.
name: fig8b_wall
obstacles:
  - {name: wall, type: plane, point: [1.0, 0, 0], normal: [-1, 0, 0]}
