# Paper Fig. 8(b): the kite of Fig. 8(a) while an obstacle the operator does not notice stands
# where the unconstrained slave path (Table 1 mapping) would cross it (data/scenes/fig8b_wall.yaml).
name: kite_wall_table1
description: "Paper Fig. 8(b): the kite with a wall across the slave's unconstrained path; the safety layer slows only the joints moving towards it and raises alarms (the paper's Table 1, with the slave elbow zero)."
motion: kite
robot: lingxi5
mapping: table
table: lingxi5_table1    # the paper's Table 1 (docs/mapping.md)
scene: fig8b_wall
safety: {kappa: 4, caution_distance: 0.20, stop_distance: 0.06, law: step}
rate: 100          # [Hz] control rate
