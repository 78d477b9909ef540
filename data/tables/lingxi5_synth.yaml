# Synthesised by `teleomap synthesize lingxi5` (docs/mapping.md, "Table synthesis"): Eq. 1 rows
# fitted to posture-consistent targets over the operator's habitual workspace. Regenerate
# rather than edit by hand. Angles in rad.
name: lingxi5_synth
master_model: human_right_arm
slave_model: lingxi5
synthesis: {samples: 6000, seed: 1, segments: 3, natural: 1, scale: 1.3448, centre: mid_range, limit_margin: 0.05, tip: tool_link, habitual: lingxi5_habitual}
slave_offset:
  base_yaw: -0.43617561
  shoulder_pitch: -0.98767685
  elbow_pitch: 2.02124412
  wrist_pitch: 0.86866166
  wrist_roll: -1.18758772
rows:
  - {motion: "shoulder_pitch -> base_yaw", master: shoulder_pitch, slave: base_yaw, k: 0.01176461, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> base_yaw", master: shoulder_pitch, slave: base_yaw, k: 0.06127092, d: 0.01400301, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> base_yaw", master: shoulder_pitch, slave: base_yaw, k: 0.00289588, d: 0.08693167, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> base_yaw", master: shoulder_yaw, slave: base_yaw, k: 0.66974613, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> base_yaw", master: shoulder_yaw, slave: base_yaw, k: 0.73988768, d: 0.52601738, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> base_yaw", master: shoulder_yaw, slave: base_yaw, k: 0.69312890, d: 1.10712380, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> base_yaw", master: upper_arm_roll, slave: base_yaw, k: -0.28004704, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> base_yaw", master: upper_arm_roll, slave: base_yaw, k: -0.33074997, d: -0.24438714, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> base_yaw", master: upper_arm_roll, slave: base_yaw, k: -0.18500529, d: -0.53302094, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> base_yaw", master: elbow_pitch, slave: base_yaw, k: -0.13316943, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> base_yaw", master: elbow_pitch, slave: base_yaw, k: -0.16422209, d: -0.11621252, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> base_yaw", master: elbow_pitch, slave: base_yaw, k: -0.20308787, d: -0.25952366, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> base_yaw", master: forearm_roll, slave: base_yaw, k: 0.03061249, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> base_yaw", master: forearm_roll, slave: base_yaw, k: 0.03500726, d: 0.03027575, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> base_yaw", master: forearm_roll, slave: base_yaw, k: 0.00863193, d: 0.06489793, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> base_yaw", master: wrist_pitch, slave: base_yaw, k: 0.06134450, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> base_yaw", master: wrist_pitch, slave: base_yaw, k: 0.11587966, d: 0.04281846, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> base_yaw", master: wrist_pitch, slave: base_yaw, k: 0.16513112, d: 0.12370246, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> base_yaw", master: wrist_yaw, slave: base_yaw, k: 0.06987048, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> base_yaw", master: wrist_yaw, slave: base_yaw, k: 0.11626507, d: 0.02032299, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> base_yaw", master: wrist_yaw, slave: base_yaw, k: 0.07999654, d: 0.05414063, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> shoulder_pitch", master: shoulder_pitch, slave: shoulder_pitch, k: 0.85320871, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> shoulder_pitch", master: shoulder_pitch, slave: shoulder_pitch, k: 0.59871664, d: 1.01554485, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> shoulder_pitch", master: shoulder_pitch, slave: shoulder_pitch, k: 0.20548231, d: 1.72817657, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> shoulder_pitch", master: shoulder_yaw, slave: shoulder_pitch, k: -0.13797257, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> shoulder_pitch", master: shoulder_yaw, slave: shoulder_pitch, k: 0.06286779, d: -0.10836341, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> shoulder_pitch", master: shoulder_yaw, slave: shoulder_pitch, k: 0.26110683, d: -0.05898716, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> shoulder_pitch", master: upper_arm_roll, slave: shoulder_pitch, k: -0.03631593, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> shoulder_pitch", master: upper_arm_roll, slave: shoulder_pitch, k: -0.17286515, d: -0.03169163, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> shoulder_pitch", master: upper_arm_roll, slave: shoulder_pitch, k: -0.36358535, d: -0.18254493, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> shoulder_pitch", master: elbow_pitch, slave: shoulder_pitch, k: 0.38516518, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> shoulder_pitch", master: elbow_pitch, slave: shoulder_pitch, k: 0.28434952, d: 0.33612082, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> shoulder_pitch", master: elbow_pitch, slave: shoulder_pitch, k: -0.06129938, d: 0.58426317, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> shoulder_pitch", master: forearm_roll, slave: shoulder_pitch, k: -0.07122262, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> shoulder_pitch", master: forearm_roll, slave: shoulder_pitch, k: -0.03881510, d: -0.07043917, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> shoulder_pitch", master: forearm_roll, slave: shoulder_pitch, k: -0.00520988, d: -0.10882730, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> shoulder_pitch", master: wrist_pitch, slave: shoulder_pitch, k: 0.11313492, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> shoulder_pitch", master: wrist_pitch, slave: shoulder_pitch, k: 0.00674609, d: 0.07896817, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> shoulder_pitch", master: wrist_pitch, slave: shoulder_pitch, k: -0.08796648, d: 0.08367694, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> shoulder_pitch", master: wrist_yaw, slave: shoulder_pitch, k: -0.06807933, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> shoulder_pitch", master: wrist_yaw, slave: shoulder_pitch, k: -0.11846774, d: -0.01980201, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> shoulder_pitch", master: wrist_yaw, slave: shoulder_pitch, k: -0.10596557, d: -0.05426032, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> elbow_pitch", master: shoulder_pitch, slave: elbow_pitch, k: -1.19519739, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> elbow_pitch", master: shoulder_pitch, slave: elbow_pitch, k: -0.36739657, d: -1.42260215, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> elbow_pitch", master: shoulder_pitch, slave: elbow_pitch, k: 0.13588732, d: -1.85990159, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> elbow_pitch", master: shoulder_yaw, slave: elbow_pitch, k: 0.25263830, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> elbow_pitch", master: shoulder_yaw, slave: elbow_pitch, k: 0.01879094, d: 0.19842165, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> elbow_pitch", master: shoulder_yaw, slave: elbow_pitch, k: -0.29122568, d: 0.21318002, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> elbow_pitch", master: upper_arm_roll, slave: elbow_pitch, k: 0.11966417, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> elbow_pitch", master: upper_arm_roll, slave: elbow_pitch, k: 0.11585581, d: 0.10442669, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> elbow_pitch", master: upper_arm_roll, slave: elbow_pitch, k: 0.32456547, d: 0.20552996, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> elbow_pitch", master: elbow_pitch, slave: elbow_pitch, k: -0.31129698, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> elbow_pitch", master: elbow_pitch, slave: elbow_pitch, k: -0.10900802, d: -0.27165850, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> elbow_pitch", master: elbow_pitch, slave: elbow_pitch, k: 0.47627037, d: -0.36678616, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> elbow_pitch", master: forearm_roll, slave: elbow_pitch, k: 0.09897695, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> elbow_pitch", master: forearm_roll, slave: elbow_pitch, k: 0.07065821, d: 0.09788821, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> elbow_pitch", master: forearm_roll, slave: elbow_pitch, k: 0.06284836, d: 0.16776918, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> elbow_pitch", master: wrist_pitch, slave: elbow_pitch, k: -0.20556660, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> elbow_pitch", master: wrist_pitch, slave: elbow_pitch, k: -0.00060047, d: -0.14348548, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> elbow_pitch", master: wrist_pitch, slave: elbow_pitch, k: 0.14073897, d: -0.14390461, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> elbow_pitch", master: wrist_yaw, slave: elbow_pitch, k: 0.08984239, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> elbow_pitch", master: wrist_yaw, slave: elbow_pitch, k: 0.19347073, d: 0.02613216, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> elbow_pitch", master: wrist_yaw, slave: elbow_pitch, k: 0.17605239, d: 0.08240634, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> wrist_pitch", master: shoulder_pitch, slave: wrist_pitch, k: 0.19544861, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> wrist_pitch", master: shoulder_pitch, slave: wrist_pitch, k: -0.48366876, d: 0.23263573, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> wrist_pitch", master: shoulder_pitch, slave: wrist_pitch, k: 0.10143717, d: -0.34305849, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> wrist_pitch", master: shoulder_yaw, slave: wrist_pitch, k: 0.07630932, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> wrist_pitch", master: shoulder_yaw, slave: wrist_pitch, k: -0.12468082, d: 0.05993320, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> wrist_pitch", master: shoulder_yaw, slave: wrist_pitch, k: -0.03248516, d: -0.03799089, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> wrist_pitch", master: upper_arm_roll, slave: wrist_pitch, k: -0.11716858, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> wrist_pitch", master: upper_arm_roll, slave: wrist_pitch, k: 0.02852875, d: -0.10224887, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> wrist_pitch", master: upper_arm_roll, slave: wrist_pitch, k: 0.17366960, d: -0.07735284, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> wrist_pitch", master: elbow_pitch, slave: wrist_pitch, k: -0.09194885, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> wrist_pitch", master: elbow_pitch, slave: wrist_pitch, k: 0.03343810, d: -0.08024070, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> wrist_pitch", master: elbow_pitch, slave: wrist_pitch, k: 0.05778921, d: -0.05106039, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> wrist_pitch", master: forearm_roll, slave: wrist_pitch, k: -0.07409065, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> wrist_pitch", master: forearm_roll, slave: wrist_pitch, k: -0.08240497, d: -0.07327565, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> wrist_pitch", master: forearm_roll, slave: wrist_pitch, k: -0.23693555, d: -0.15477416, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> wrist_pitch", master: wrist_pitch, slave: wrist_pitch, k: 0.15858045, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> wrist_pitch", master: wrist_pitch, slave: wrist_pitch, k: 0.02785908, d: 0.11068915, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> wrist_pitch", master: wrist_pitch, slave: wrist_pitch, k: -0.04558272, d: 0.13013479, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> wrist_pitch", master: wrist_yaw, slave: wrist_pitch, k: -0.23218968, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> wrist_pitch", master: wrist_yaw, slave: wrist_pitch, k: -0.26745320, d: -0.06753624, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> wrist_pitch", master: wrist_yaw, slave: wrist_pitch, k: -0.19858688, d: -0.14532946, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> wrist_roll", master: shoulder_pitch, slave: wrist_roll, k: 0.27595087, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> wrist_roll", master: shoulder_pitch, slave: wrist_roll, k: 0.73322955, d: 0.32845479, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> wrist_roll", master: shoulder_pitch, slave: wrist_roll, k: 0.36718394, d: 1.20119258, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> wrist_roll", master: shoulder_yaw, slave: wrist_roll, k: -0.14975186, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> wrist_roll", master: shoulder_yaw, slave: wrist_roll, k: 0.06013496, d: -0.11761483, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> wrist_roll", master: shoulder_yaw, slave: wrist_roll, k: -0.04071417, d: -0.07038495, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> wrist_roll", master: upper_arm_roll, slave: wrist_roll, k: 0.17313324, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> wrist_roll", master: upper_arm_roll, slave: wrist_roll, k: -0.12154368, d: 0.15108725, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> wrist_roll", master: upper_arm_roll, slave: wrist_roll, k: -0.08357638, d: 0.04502038, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> wrist_roll", master: elbow_pitch, slave: wrist_roll, k: 0.60079982, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> wrist_roll", master: elbow_pitch, slave: wrist_roll, k: 0.38750369, d: 0.52429798, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> wrist_roll", master: elbow_pitch, slave: wrist_roll, k: 0.23023232, d: 0.86245953, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> wrist_roll", master: forearm_roll, slave: wrist_roll, k: 0.38274366, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> wrist_roll", master: forearm_roll, slave: wrist_roll, k: 0.49585051, d: 0.37853347, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> wrist_roll", master: forearm_roll, slave: wrist_roll, k: 0.50627299, d: 0.86892963, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> wrist_roll", master: wrist_pitch, slave: wrist_roll, k: -0.11051673, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> wrist_roll", master: wrist_pitch, slave: wrist_roll, k: -0.04452022, d: -0.07714068, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> wrist_roll", master: wrist_pitch, slave: wrist_roll, k: 0.09830504, d: -0.10821579, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> wrist_roll", master: wrist_yaw, slave: wrist_roll, k: -0.44482989, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> wrist_roll", master: wrist_yaw, slave: wrist_roll, k: -0.54981583, d: -0.12938619, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> wrist_roll", master: wrist_yaw, slave: wrist_roll, k: -0.55077516, d: -0.28930928, q0: 0.23273333, range: [0.23273333, 0.52360000]}
