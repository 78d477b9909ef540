# Paper Fig. 8(b): the kite of Fig. 8(a) while an obstacle the operator does not notice stands
# where the unconstrained slave path (the synthesized table) would cross it (data/scenes/fig8b_wall_left.yaml).
name: kite_wall_table
description: "Paper Fig. 8(b): the kite with a wall across the slave's unconstrained path; the safety layer slows only the joints moving towards it and raises alarms (synthesized table, the lingxi5 default)."
motion: kite
robot: lingxi5
mapping: table
scene: fig8b_wall_left
safety: {kappa: 4, caution_distance: 0.20, stop_distance: 0.06, law: step}
rate: 100          # [Hz] control rate
