# The paper's Fig. 8(b): an obstacle the operator does not notice, standing where the
# unconstrained slave path of the kite motion (Table 1 mapping) would cross it. In the paper it
# is a wall, the plane x = -1000 mm of the figure's frame, cutting off one corner of the kite.
# Here the mapped kite is drawn by the Lingxi's gripper behind its base (x = -0.36 .. -0.45 m),
# 0.24 m wide (y = -0.126 .. 0.116 m) and 0.55 m high (z = 0.35 .. 0.89 m); since the kite's width
# comes from base yaw, a vertical wall beside its corner would stand against the forearm too. So
# the kite's lowest corner is cut instead: the slab's face z = 0.45 m lies 0.15 m into the
# gripper's capsule there. The slab stands behind the base (x < -0.3 m), clear of the upper arm,
# and more than the caution distance below the start pose.
name: fig8b_wall
obstacles:
  - {name: wall, type: box, center: [-0.65, 0.0, 0.2], size: [0.7, 0.8, 0.5]}
