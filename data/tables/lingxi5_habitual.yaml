# Habitual workspaces (paper section 3, Figs. 3-4): the part of each side's joint ranges used in
# daily work, in front of the body. The paper shows them only as pictures (blue curves), with no
# numbers, so every range below is OURS, with its reason. Angles in radians ("pi/4" allowed).
# The mapper clamps master angles into the master ranges (and into the ranges the table's
# segments cover) and flags the clamp; `teleomap calibrate` derives k and d from a pair of ranges.
name: lingxi5_habitual
master_model: human_right_arm
slave_model: lingxi5
master: operator_habitual   # the operator's ranges (data/tables/operator_habitual.yaml)
slave:
  base_yaw:       {range: [-pi/2, pi/2],  source: "front half-space of the wheelchair mount (paper Fig. 4: habitual workspace in front)"}
  shoulder_pitch: {range: [-pi/4, pi/2],  source: "ours: from 45 deg below horizontal to vertical (paper Fig. 4)"}
  elbow_pitch:    {range: [0, 2.618],     source: "ours: the folding side only, as the human elbow"}
  wrist_pitch:    {range: [-2.094, 2.094], source: "lingxi5.urdf limits (assumed)"}
  wrist_roll:     {range: [-pi, pi],      source: "lingxi5.urdf limits (assumed)"}
