# Paper Fig. 8(b) for the synthesized lingxi5 table: a wall the operator does not notice stands
# across the left part of the kite the slave draws (unconstrained, the tool reaches y = 0.31 m;
# the wall's face is at y = 0.27 m, 0.4 m cube around the kite's left tip), so that the safety layer must slow exactly the joints moving
# towards it. Positions in the robot base frame [m].
name: fig8b_wall_left
obstacles:
  - {name: wall, type: box, center: [0.65, 0.47, 1.03], size: [0.4, 0.4, 0.4]}
