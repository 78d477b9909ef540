# Habitual workspace of the UR5 as a teleoperated arm (docs/mapping.md, "Robot profiles"): the
# operator's ranges are the shared ones; the slave's keep the arm in front of its base, elbow up.
# OURS: the UR5's own limits are +-2 pi on most joints, far wider than any habitual use.
name: ur5_habitual
master_model: human_right_arm
slave_model: ur5
master: operator_habitual
slave:
  shoulder_pan_joint:  {range: [pi/4, 7*pi/4],  source: "ours: the arm of ur5.urdf points along -x at pan 0; pan pi puts it in front (+x), +-3 pi/4 around it"}
  shoulder_lift_joint: {range: [-pi, 0.5],      source: "ours: from horizontal back over vertical (-pi/2) to 30 deg below horizontal in front"}
  elbow_joint:         {range: [-2.8, 2.8],     source: "ours: UR elbow limits less 20 deg (self-collision of forearm and upper arm)"}
  wrist_1_joint:       {range: [-2*pi, pi],     source: "ours"}
  wrist_2_joint:       {range: [-2*pi, pi],     source: "ours"}
  wrist_3_joint:       {range: [-pi, pi],       source: "ours: one turn of the tool flange"}
