# The operator's habitual workspace (paper section 3, Fig. 3): the part of each arm joint's range
# used in daily work, in front of the body. Shared by every robot's habitual file
# (`master: operator_habitual`) and sampled by `teleomap synthesize`. The paper shows it only as
# a picture (blue curves), so every range below is OURS, with its reason. Angles in rad in the
# human model's coordinates (docs/conventions.md); "pi/4" allowed.
name: operator_habitual
master_model: human_right_arm
master:
  shoulder_pitch: {range: [-2.0, pi/2],   source: "arm hanging down and 25 deg behind the body (the arm swing of walking, CMU 16_11; AAOS 1965 extension 60 deg) to straight up (flexion 180 deg from hanging; paper Fig. 3)"}
  shoulder_yaw:   {range: [-pi/4, pi/2],  source: "AAOS 1965 horizontal adduction/abduction, limited to the front of the body (paper Fig. 3)"}
  upper_arm_roll: {range: [-pi/3, pi/2],  source: "Kapandji: lateral rotation 60 deg (of 80) to medial rotation 90 deg (of 95); the CMU clips use -48 to +60 deg in a wave (141_16)"}
  elbow_pitch:    {range: [0, 2.618],     source: "AAOS 1965 elbow flexion 0-150 deg"}
  forearm_roll:   {range: [0, 2.967],     source: "counted from the thumb-up neutral (docs/conventions.md, q5 = pi/2): pronation 90 deg to palm down (the paper's motions hold the palm down), supination 80 deg (AAOS 1965)"}
  wrist_pitch:    {range: [-1.047, 1.047], source: "AAOS 1965 flexion 80 / extension 70 deg, narrowed to +-60 deg of daily use (Ryu et al. 1991, J Hand Surg 16A: 40 deg flexion / 40 deg extension functional)"}
  wrist_yaw:      {range: [-0.349, 0.524], source: "AAOS 1965 radial 20 / ulnar 30 deg"}
