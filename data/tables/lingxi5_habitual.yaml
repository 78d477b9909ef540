# Habitual workspaces (paper section 3, Figs. 3-4): the part of each side's joint ranges used in
# daily work, in front of the body. The paper shows them only as pictures (blue curves), with no
# numbers, so every range below is OURS, with its reason. Angles in radians ("pi/4" allowed).
# The mapper clamps master angles into the master ranges (and into the ranges the table's
# segments cover) and flags the clamp; `teleomap calibrate` derives k and d from a pair of ranges.
name: lingxi5_habitual
master_model: human_right_arm
slave_model: lingxi5
master:
  shoulder_pitch: {range: [-pi/2, pi/2],  source: "front half-space, arm hanging down to straight up (AAOS 1965 flexion 180 deg from hanging; extension behind the body excluded as not habitual, paper Fig. 3)"}
  shoulder_yaw:   {range: [-pi/4, pi/2],  source: "AAOS 1965 horizontal adduction/abduction, limited to the front of the body (paper Fig. 3)"}
  upper_arm_roll: {range: [0, pi/2],      source: "domain of the paper's Table 1 shoulder-roll segments (q3 in [0, pi/2]); Kapandji medial rotation 95 deg"}
  elbow_pitch:    {range: [0, 2.618],     source: "AAOS 1965 elbow flexion 0-150 deg"}
  forearm_roll:   {range: [-1.396, 1.396], source: "AAOS 1965 pronation/supination 80 deg each"}
  wrist_pitch:    {range: [-1.047, 1.047], source: "AAOS 1965 flexion 80 / extension 70 deg, narrowed to +-60 deg of daily use (Ryu et al. 1991, J Hand Surg 16A: 40 deg flexion / 40 deg extension functional)"}
  wrist_yaw:      {range: [-0.349, 0.524], source: "AAOS 1965 radial 20 / ulnar 30 deg"}
slave:
  base_yaw:       {range: [-pi/2, pi/2],  source: "front half-space of the wheelchair mount (paper Fig. 4: habitual workspace in front)"}
  shoulder_pitch: {range: [-pi/4, pi/2],  source: "ours: from 45 deg below horizontal to vertical (paper Fig. 4)"}
  elbow_pitch:    {range: [0, 2.618],     source: "ours: the folding side only, as the human elbow"}
  wrist_pitch:    {range: [-2.094, 2.094], source: "lingxi5.urdf limits (assumed)"}
  wrist_roll:     {range: [-pi, pi],      source: "lingxi5.urdf limits (assumed)"}
