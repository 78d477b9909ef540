# Synthesised by `teleomap synthesize ur5` (docs/mapping.md, "Table synthesis"): Eq. 1 rows
# fitted to posture-consistent targets over the operator's habitual workspace. Regenerate
# rather than edit by hand. Angles in rad.
name: ur5_synth
master_model: human_right_arm
slave_model: ur5
synthesis: {samples: 2500, seed: 1, segments: 3, natural: 1, scale: 1.0045, limit_margin: 0.05, tip: tool0, habitual: ur5_habitual}
slave_offset:
  shoulder_pan_joint: 3.50714711
  shoulder_lift_joint: 0.87014319
  elbow_joint: -2.29601085
  wrist_1_joint: -2.15745902
  wrist_2_joint: -2.07726440
  wrist_3_joint: 1.41843066
rows:
  - {motion: "shoulder_pitch -> shoulder_pan_joint", master: shoulder_pitch, slave: shoulder_pan_joint, k: -0.07522316, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> shoulder_pan_joint", master: shoulder_pitch, slave: shoulder_pan_joint, k: -0.07996133, d: -0.08953552, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> shoulder_pan_joint", master: shoulder_pitch, slave: shoulder_pan_joint, k: 0.09414755, d: -0.18471074, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> shoulder_pan_joint", master: shoulder_yaw, slave: shoulder_pan_joint, k: -0.67024453, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> shoulder_pan_joint", master: shoulder_yaw, slave: shoulder_pan_joint, k: -0.84198251, d: -0.52640882, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> shoulder_pan_joint", master: shoulder_yaw, slave: shoulder_pan_joint, k: -0.80913145, d: -1.18770033, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> shoulder_pan_joint", master: upper_arm_roll, slave: shoulder_pan_joint, k: 0.29754674, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> shoulder_pan_joint", master: upper_arm_roll, slave: shoulder_pan_joint, k: 0.30358352, d: 0.25965851, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> shoulder_pan_joint", master: upper_arm_roll, slave: shoulder_pan_joint, k: 0.16474341, d: 0.52458512, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> shoulder_pan_joint", master: elbow_pitch, slave: shoulder_pan_joint, k: 0.08719369, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> shoulder_pan_joint", master: elbow_pitch, slave: shoulder_pan_joint, k: 0.16977653, d: 0.07609103, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> shoulder_pan_joint", master: elbow_pitch, slave: shoulder_pan_joint, k: 0.15624936, d: 0.22424935, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> shoulder_pan_joint", master: forearm_roll, slave: shoulder_pan_joint, k: 0.01205314, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> shoulder_pan_joint", master: forearm_roll, slave: shoulder_pan_joint, k: 0.01693173, d: 0.01192055, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> shoulder_pan_joint", master: forearm_roll, slave: shoulder_pan_joint, k: 0.01336369, d: 0.02866603, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> shoulder_pan_joint", master: wrist_pitch, slave: shoulder_pan_joint, k: -0.03280091, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> shoulder_pan_joint", master: wrist_pitch, slave: shoulder_pan_joint, k: -0.04762524, d: -0.02289503, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> shoulder_pan_joint", master: wrist_pitch, slave: shoulder_pan_joint, k: -0.03306071, d: -0.05613745, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "shoulder_pitch -> shoulder_lift_joint", master: shoulder_pitch, slave: shoulder_lift_joint, k: -0.83596270, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> shoulder_lift_joint", master: shoulder_pitch, slave: shoulder_lift_joint, k: -0.48313246, d: -0.99501752, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> shoulder_lift_joint", master: shoulder_pitch, slave: shoulder_lift_joint, k: -0.25058192, d: -1.57007339, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> shoulder_lift_joint", master: shoulder_yaw, slave: shoulder_lift_joint, k: 0.17638801, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> shoulder_lift_joint", master: shoulder_yaw, slave: shoulder_lift_joint, k: -0.14472370, d: 0.13853482, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> shoulder_lift_joint", master: shoulder_yaw, slave: shoulder_lift_joint, k: -0.41512673, d: 0.02486910, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> shoulder_lift_joint", master: upper_arm_roll, slave: shoulder_lift_joint, k: -0.09101069, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> shoulder_lift_joint", master: upper_arm_roll, slave: shoulder_lift_joint, k: 0.14297252, d: -0.07942181, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> shoulder_lift_joint", master: upper_arm_roll, slave: shoulder_lift_joint, k: 0.18130213, d: 0.04534524, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> shoulder_lift_joint", master: elbow_pitch, slave: shoulder_lift_joint, k: -0.35730236, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> shoulder_lift_joint", master: elbow_pitch, slave: shoulder_lift_joint, k: -0.36448277, d: -0.31180586, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> shoulder_lift_joint", master: elbow_pitch, slave: shoulder_lift_joint, k: -0.18287842, d: -0.62987783, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "wrist_pitch -> shoulder_lift_joint", master: wrist_pitch, slave: shoulder_lift_joint, k: -0.03192835, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> shoulder_lift_joint", master: wrist_pitch, slave: shoulder_lift_joint, k: -0.03857015, d: -0.02228599, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> shoulder_lift_joint", master: wrist_pitch, slave: shoulder_lift_joint, k: -0.06836744, d: -0.04920796, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> shoulder_lift_joint", master: wrist_yaw, slave: shoulder_lift_joint, k: 0.06612344, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> shoulder_lift_joint", master: wrist_yaw, slave: shoulder_lift_joint, k: 0.05533636, d: 0.01923310, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> shoulder_lift_joint", master: wrist_yaw, slave: shoulder_lift_joint, k: 0.00905402, d: 0.03532861, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> elbow_joint", master: shoulder_pitch, slave: elbow_joint, k: 1.34315433, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> elbow_joint", master: shoulder_pitch, slave: elbow_joint, k: 0.29235776, d: 1.59871018, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> elbow_joint", master: shoulder_pitch, slave: elbow_joint, k: 0.08753620, d: 1.94669352, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> elbow_joint", master: shoulder_yaw, slave: elbow_joint, k: -0.44209100, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> elbow_joint", master: shoulder_yaw, slave: elbow_joint, k: 0.01100845, d: -0.34721746, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> elbow_joint", master: shoulder_yaw, slave: elbow_joint, k: 0.52270554, d: -0.33857145, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> elbow_joint", master: upper_arm_roll, slave: elbow_joint, k: 0.10927512, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> elbow_joint", master: upper_arm_roll, slave: elbow_joint, k: -0.10476658, d: 0.09536053, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> elbow_joint", master: upper_arm_roll, slave: elbow_joint, k: -0.11265772, d: 0.00393444, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> elbow_joint", master: elbow_pitch, slave: elbow_joint, k: 0.34244960, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> elbow_joint", master: elbow_pitch, slave: elbow_joint, k: 0.29048423, d: 0.29884435, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> elbow_joint", master: elbow_pitch, slave: elbow_joint, k: -0.05835428, d: 0.55234025, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "wrist_pitch -> elbow_joint", master: wrist_pitch, slave: elbow_joint, k: 0.04703324, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> elbow_joint", master: wrist_pitch, slave: elbow_joint, k: 0.04126664, d: 0.03282920, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> elbow_joint", master: wrist_pitch, slave: elbow_joint, k: 0.07220364, d: 0.06163332, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> elbow_joint", master: wrist_yaw, slave: elbow_joint, k: -0.07398546, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> elbow_joint", master: wrist_yaw, slave: elbow_joint, k: -0.07202462, d: -0.02151990, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> elbow_joint", master: wrist_yaw, slave: elbow_joint, k: -0.05204233, d: -0.04246946, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> wrist_1_joint", master: shoulder_pitch, slave: wrist_1_joint, k: -0.58705054, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> wrist_1_joint", master: shoulder_pitch, slave: wrist_1_joint, k: 0.22770062, d: -0.69874598, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> wrist_1_joint", master: shoulder_pitch, slave: wrist_1_joint, k: 0.13017153, d: -0.42772180, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> wrist_1_joint", master: shoulder_yaw, slave: wrist_1_joint, k: 0.12691024, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> wrist_1_joint", master: shoulder_yaw, slave: wrist_1_joint, k: 0.08616991, d: 0.09967507, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> wrist_1_joint", master: shoulder_yaw, slave: wrist_1_joint, k: -0.11338649, d: 0.16735276, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> wrist_1_joint", master: upper_arm_roll, slave: wrist_1_joint, k: 0.12153490, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> wrist_1_joint", master: upper_arm_roll, slave: wrist_1_joint, k: 0.36503123, d: 0.10605921, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> wrist_1_joint", master: upper_arm_roll, slave: wrist_1_joint, k: 0.27325415, d: 0.42460905, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> wrist_1_joint", master: elbow_pitch, slave: wrist_1_joint, k: -0.14908440, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> wrist_1_joint", master: elbow_pitch, slave: wrist_1_joint, k: -0.05454283, d: -0.13010099, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> wrist_1_joint", master: elbow_pitch, slave: wrist_1_joint, k: 0.33388919, d: -0.17769870, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> wrist_1_joint", master: forearm_roll, slave: wrist_1_joint, k: 0.01896937, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> wrist_1_joint", master: forearm_roll, slave: wrist_1_joint, k: 0.03156290, d: 0.01876070, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> wrist_1_joint", master: forearm_roll, slave: wrist_1_joint, k: 0.04910641, d: 0.04997642, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> wrist_1_joint", master: wrist_pitch, slave: wrist_1_joint, k: -0.12545227, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> wrist_1_joint", master: wrist_pitch, slave: wrist_1_joint, k: -0.10868445, d: -0.08756569, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> wrist_1_joint", master: wrist_pitch, slave: wrist_1_joint, k: 0.03625792, d: -0.16342743, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> wrist_1_joint", master: wrist_yaw, slave: wrist_1_joint, k: 0.26001804, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> wrist_1_joint", master: wrist_yaw, slave: wrist_1_joint, k: 0.24277402, d: 0.07563058, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> wrist_1_joint", master: wrist_yaw, slave: wrist_1_joint, k: 0.47398386, d: 0.14624545, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> wrist_2_joint", master: shoulder_pitch, slave: wrist_2_joint, k: -0.00616864, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> wrist_2_joint", master: shoulder_pitch, slave: wrist_2_joint, k: 0.06005084, d: -0.00734232, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> wrist_2_joint", master: shoulder_pitch, slave: wrist_2_joint, k: -0.13501909, d: 0.06413411, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> wrist_2_joint", master: shoulder_yaw, slave: wrist_2_joint, k: 0.18078731, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> wrist_2_joint", master: shoulder_yaw, slave: wrist_2_joint, k: 0.21324536, d: 0.14199002, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> wrist_2_joint", master: shoulder_yaw, slave: wrist_2_joint, k: -0.02274160, d: 0.30947253, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> wrist_2_joint", master: upper_arm_roll, slave: wrist_2_joint, k: 0.49990328, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> wrist_2_joint", master: upper_arm_roll, slave: wrist_2_joint, k: 0.72576744, d: 0.43624791, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> wrist_2_joint", master: upper_arm_roll, slave: wrist_2_joint, k: 0.41683297, d: 1.06959949, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> wrist_2_joint", master: elbow_pitch, slave: wrist_2_joint, k: 0.18590989, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> wrist_2_joint", master: elbow_pitch, slave: wrist_2_joint, k: 0.04415336, d: 0.16223737, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> wrist_2_joint", master: elbow_pitch, slave: wrist_2_joint, k: 0.60360205, d: 0.20076853, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> wrist_2_joint", master: forearm_roll, slave: wrist_2_joint, k: -0.03055960, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> wrist_2_joint", master: forearm_roll, slave: wrist_2_joint, k: 0.01367408, d: -0.03022345, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> wrist_2_joint", master: forearm_roll, slave: wrist_2_joint, k: -0.03175989, d: -0.01669978, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> wrist_2_joint", master: wrist_pitch, slave: wrist_2_joint, k: -0.33685575, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> wrist_2_joint", master: wrist_pitch, slave: wrist_2_joint, k: -0.33075009, d: -0.23512531, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> wrist_2_joint", master: wrist_pitch, slave: wrist_2_joint, k: -0.54602599, d: -0.46598888, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> wrist_2_joint", master: wrist_yaw, slave: wrist_2_joint, k: -0.11646678, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> wrist_2_joint", master: wrist_yaw, slave: wrist_2_joint, k: -0.18780625, d: -0.03387630, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> wrist_2_joint", master: wrist_yaw, slave: wrist_2_joint, k: -0.02390599, d: -0.08850288, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> wrist_3_joint", master: shoulder_pitch, slave: wrist_3_joint, k: -0.12404351, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> wrist_3_joint", master: shoulder_pitch, slave: wrist_3_joint, k: -0.17252990, d: -0.14764470, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> wrist_3_joint", master: shoulder_pitch, slave: wrist_3_joint, k: -0.24293321, d: -0.35300107, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> wrist_3_joint", master: shoulder_yaw, slave: wrist_3_joint, k: -0.36837832, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> wrist_3_joint", master: shoulder_yaw, slave: wrist_3_joint, k: -0.17193990, d: -0.28932365, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> wrist_3_joint", master: shoulder_yaw, slave: wrist_3_joint, k: -0.18568652, d: -0.42436494, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> wrist_3_joint", master: upper_arm_roll, slave: wrist_3_joint, k: -0.71737936, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> wrist_3_joint", master: upper_arm_roll, slave: wrist_3_joint, k: -1.03466165, d: -0.62603159, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> wrist_3_joint", master: upper_arm_roll, slave: wrist_3_joint, k: -0.49449863, d: -1.52894421, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> wrist_3_joint", master: elbow_pitch, slave: wrist_3_joint, k: -0.03675515, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> wrist_3_joint", master: elbow_pitch, slave: wrist_3_joint, k: -0.13540448, d: -0.03207499, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> wrist_3_joint", master: elbow_pitch, slave: wrist_3_joint, k: -0.75408056, d: -0.15023797, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> wrist_3_joint", master: forearm_roll, slave: wrist_3_joint, k: 0.78034375, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> wrist_3_joint", master: forearm_roll, slave: wrist_3_joint, k: 0.92258068, d: 0.77175997, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> wrist_3_joint", master: forearm_roll, slave: wrist_3_joint, k: 0.88668621, d: 1.68419226, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> wrist_3_joint", master: wrist_pitch, slave: wrist_3_joint, k: 0.07973370, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> wrist_3_joint", master: wrist_pitch, slave: wrist_3_joint, k: 0.06040718, d: 0.05565413, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> wrist_3_joint", master: wrist_pitch, slave: wrist_3_joint, k: 0.17596247, d: 0.09781834, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> wrist_3_joint", master: wrist_yaw, slave: wrist_3_joint, k: 0.04609912, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> wrist_3_joint", master: wrist_yaw, slave: wrist_3_joint, k: 0.18687057, d: 0.01340870, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> wrist_3_joint", master: wrist_yaw, slave: wrist_3_joint, k: -0.08494547, d: 0.06776312, q0: 0.23273333, range: [0.23273333, 0.52360000]}
