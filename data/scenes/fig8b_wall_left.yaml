# Paper Fig. 8(b) for the synthesized lingxi5 table: a wall the operator does not notice stands
# across the left part of the kite the slave draws, so that the safety layer must slow exactly
# the joints moving towards it. Unconstrained, the wrist link's origin reaches y = 0.371 m (its
# 0.05 m capsule 0.42 m) and the tool 0.324 m on the kite's left tip; the wall's face is at
# y = 0.36 m (0.4 m cube). With the table of 2026-12-16 it stood at 0.27 m (the tool then reached
# 0.31 m); for today's table that put the arm within the 0.2 m caution distance on most of the
# kite instead of its left part. Positions in the robot base frame [m].
name: fig8b_wall_left
obstacles:
  - {name: wall, type: box, center: [0.65, 0.56, 1.03], size: [0.4, 0.4, 0.4]}
