# Paper Fig. 8(b) for the synthesized lingxi5 table: a wall the operator does not notice stands
# across the left part of the kite the slave draws, so that the safety layer must slow exactly
# the joints moving towards it. Unconstrained, the wrist link's origin reaches y = 0.183 m (its
# 0.05 m capsule 0.233 m) and the tool 0.150 m on the kite's left tip; the wall's face is at
# y = 0.172 m (0.4 m cube). Since 2026-12-22 the table's tool goal draws the kite as a 0.87 copy
# of the palm's, centred (tool y from -0.109 to 0.150 m for the palm's -0.2 to 0.1 m); the rows
# alone drew it shifted left (-0.031 to 0.318 m), and the face stood at 0.36 m, 0.011 m inside the
# wrist's reach as now. Positions in the robot base frame [m].
name: fig8b_wall_left
obstacles:
  - {name: wall, type: box, center: [0.65, 0.372, 1.03], size: [0.4, 0.4, 0.4]}
