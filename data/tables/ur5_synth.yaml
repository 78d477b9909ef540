# Synthesised by `teleomap synthesize ur5` (docs/mapping.md, "Table synthesis"): Eq. 1 rows
# fitted to posture-consistent targets over the operator's habitual workspace. Regenerate
# rather than edit by hand. Angles in rad.
name: ur5_synth
master_model: human_right_arm
slave_model: ur5
synthesis: {samples: 6000, seed: 1, segments: 3, natural: 1, scale: 1.0045, centre: shoulder, limit_margin: 0.05, tip: tool0, habitual: ur5_habitual}
slave_offset:
  shoulder_pan_joint: 3.14596296
  shoulder_lift_joint: 1.48384069
  elbow_joint: -0.28528772
  wrist_1_joint: 0.62759422
  wrist_2_joint: -1.96096500
  wrist_3_joint: -0.89475554
rows:
  - {motion: "shoulder_pitch -> shoulder_pan_joint", master: shoulder_pitch, slave: shoulder_pan_joint, k: 0.12718115, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> shoulder_pan_joint", master: shoulder_pitch, slave: shoulder_pan_joint, k: -0.09968218, d: 0.15137933, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> shoulder_pan_joint", master: shoulder_pitch, slave: shoulder_pan_joint, k: -0.34103032, d: 0.03273107, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> shoulder_pan_joint", master: shoulder_yaw, slave: shoulder_pan_joint, k: -0.90901387, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> shoulder_pan_joint", master: shoulder_yaw, slave: shoulder_pan_joint, k: -0.97007653, d: -0.71393782, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> shoulder_pan_joint", master: shoulder_yaw, slave: shoulder_pan_joint, k: -0.79676035, d: -1.47583414, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> shoulder_pan_joint", master: upper_arm_roll, slave: shoulder_pan_joint, k: 0.48179126, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> shoulder_pan_joint", master: upper_arm_roll, slave: shoulder_pan_joint, k: 0.41220644, d: 0.42044219, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> shoulder_pan_joint", master: upper_arm_roll, slave: shoulder_pan_joint, k: 0.23020666, d: 0.78016017, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> shoulder_pan_joint", master: elbow_pitch, slave: shoulder_pan_joint, k: 0.12797317, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> shoulder_pan_joint", master: elbow_pitch, slave: shoulder_pan_joint, k: 0.12381827, d: 0.11167792, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> shoulder_pan_joint", master: elbow_pitch, slave: shoulder_pan_joint, k: 0.08186217, d: 0.21972999, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> shoulder_pan_joint", master: forearm_roll, slave: shoulder_pan_joint, k: 0.05041630, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> shoulder_pan_joint", master: forearm_roll, slave: shoulder_pan_joint, k: 0.03340141, d: 0.04986172, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> shoulder_pan_joint", master: forearm_roll, slave: shoulder_pan_joint, k: -0.01271541, d: 0.08289571, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> shoulder_pan_joint", master: wrist_pitch, slave: shoulder_pan_joint, k: -0.07806772, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> shoulder_pan_joint", master: wrist_pitch, slave: shoulder_pan_joint, k: -0.12368710, d: -0.05449127, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> shoulder_pan_joint", master: wrist_pitch, slave: shoulder_pan_joint, k: -0.16728082, d: -0.14082487, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> shoulder_pan_joint", master: wrist_yaw, slave: shoulder_pan_joint, k: -0.02623159, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> shoulder_pan_joint", master: wrist_yaw, slave: shoulder_pan_joint, k: -0.04631467, d: -0.00762990, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> shoulder_pan_joint", master: wrist_yaw, slave: shoulder_pan_joint, k: -0.06923035, d: -0.02110129, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> shoulder_lift_joint", master: shoulder_pitch, slave: shoulder_lift_joint, k: -0.55070067, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> shoulder_lift_joint", master: shoulder_pitch, slave: shoulder_lift_joint, k: -0.65331649, d: -0.65547998, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> shoulder_lift_joint", master: shoulder_pitch, slave: shoulder_lift_joint, k: -0.56984079, d: -1.43310002, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> shoulder_lift_joint", master: shoulder_yaw, slave: shoulder_lift_joint, k: 0.04746450, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> shoulder_lift_joint", master: shoulder_yaw, slave: shoulder_lift_joint, k: 0.00086746, d: 0.03727853, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> shoulder_lift_joint", master: shoulder_yaw, slave: shoulder_lift_joint, k: -0.03204493, d: 0.03795983, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> shoulder_lift_joint", master: upper_arm_roll, slave: shoulder_lift_joint, k: -0.18503886, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> shoulder_lift_joint", master: upper_arm_roll, slave: shoulder_lift_joint, k: 0.10282712, d: -0.16147687, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> shoulder_lift_joint", master: upper_arm_roll, slave: shoulder_lift_joint, k: 0.26049981, d: -0.07174328, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> shoulder_lift_joint", master: elbow_pitch, slave: shoulder_lift_joint, k: -0.18859014, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> shoulder_lift_joint", master: elbow_pitch, slave: shoulder_lift_joint, k: -0.16077795, d: -0.16457633, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> shoulder_lift_joint", master: elbow_pitch, slave: shoulder_lift_joint, k: -0.27625481, d: -0.30488188, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "wrist_pitch -> shoulder_lift_joint", master: wrist_pitch, slave: shoulder_lift_joint, k: -0.06913013, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> shoulder_lift_joint", master: wrist_pitch, slave: shoulder_lift_joint, k: -0.03973413, d: -0.04825283, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> shoulder_lift_joint", master: wrist_pitch, slave: shoulder_lift_joint, k: 0.02445780, d: -0.07598726, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "shoulder_pitch -> elbow_joint", master: shoulder_pitch, slave: elbow_joint, k: -0.40099658, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> elbow_joint", master: shoulder_pitch, slave: elbow_joint, k: -0.22929150, d: -0.47729237, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> elbow_joint", master: shoulder_pitch, slave: elbow_joint, k: 0.14629477, d: -0.75021011, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> elbow_joint", master: shoulder_yaw, slave: elbow_joint, k: 0.10737658, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> elbow_joint", master: shoulder_yaw, slave: elbow_joint, k: -0.01993372, d: 0.08433337, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> elbow_joint", master: shoulder_yaw, slave: elbow_joint, k: -0.05913711, d: 0.06867746, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> elbow_joint", master: upper_arm_roll, slave: elbow_joint, k: 0.03719540, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> elbow_joint", master: upper_arm_roll, slave: elbow_joint, k: 0.08647824, d: 0.03245911, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> elbow_joint", master: upper_arm_roll, slave: elbow_joint, k: 0.24058625, d: 0.10792561, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> elbow_joint", master: elbow_pitch, slave: elbow_joint, k: -0.36279797, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> elbow_joint", master: elbow_pitch, slave: elbow_joint, k: -0.68646519, d: -0.31660169, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> elbow_joint", master: elbow_pitch, slave: elbow_joint, k: -0.81942228, d: -0.91565698, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> elbow_joint", master: forearm_roll, slave: elbow_joint, k: -0.02987383, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> elbow_joint", master: forearm_roll, slave: elbow_joint, k: -0.03643271, d: -0.02954522, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> elbow_joint", master: forearm_roll, slave: elbow_joint, k: 0.02618850, d: -0.06557716, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> elbow_joint", master: wrist_pitch, slave: elbow_joint, k: 0.05790037, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> elbow_joint", master: wrist_pitch, slave: elbow_joint, k: 0.01647882, d: 0.04041446, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> elbow_joint", master: wrist_pitch, slave: elbow_joint, k: -0.07774650, d: 0.05191667, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> elbow_joint", master: wrist_yaw, slave: elbow_joint, k: 0.17497367, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> elbow_joint", master: wrist_yaw, slave: elbow_joint, k: 0.20111381, d: 0.05089401, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> elbow_joint", master: wrist_yaw, slave: elbow_joint, k: 0.19057245, d: 0.10939131, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> wrist_1_joint", master: shoulder_pitch, slave: wrist_1_joint, k: 0.33434678, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> wrist_1_joint", master: shoulder_pitch, slave: wrist_1_joint, k: 0.01333232, d: 0.39796142, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> wrist_1_joint", master: shoulder_pitch, slave: wrist_1_joint, k: -0.24520741, d: 0.41383042, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> wrist_1_joint", master: shoulder_yaw, slave: wrist_1_joint, k: -0.08746583, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> wrist_1_joint", master: shoulder_yaw, slave: wrist_1_joint, k: 0.05524043, d: -0.06869550, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> wrist_1_joint", master: shoulder_yaw, slave: wrist_1_joint, k: 0.28670248, d: -0.02530977, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> wrist_1_joint", master: upper_arm_roll, slave: wrist_1_joint, k: -0.09284304, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> wrist_1_joint", master: upper_arm_roll, slave: wrist_1_joint, k: 0.03796438, d: -0.08102084, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> wrist_1_joint", master: upper_arm_roll, slave: wrist_1_joint, k: -0.17196661, d: -0.04789067, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> wrist_1_joint", master: elbow_pitch, slave: wrist_1_joint, k: 0.01970340, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> wrist_1_joint", master: elbow_pitch, slave: wrist_1_joint, k: 0.22023244, d: 0.01719450, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> wrist_1_joint", master: elbow_pitch, slave: wrist_1_joint, k: 0.31455146, d: 0.20938401, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> wrist_1_joint", master: forearm_roll, slave: wrist_1_joint, k: -0.07683023, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> wrist_1_joint", master: forearm_roll, slave: wrist_1_joint, k: 0.04815459, d: -0.07598510, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> wrist_1_joint", master: forearm_roll, slave: wrist_1_joint, k: -0.39570969, d: -0.02836020, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> wrist_1_joint", master: wrist_pitch, slave: wrist_1_joint, k: 0.03387043, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> wrist_1_joint", master: wrist_pitch, slave: wrist_1_joint, k: -0.01404748, d: 0.02364156, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> wrist_1_joint", master: wrist_pitch, slave: wrist_1_joint, k: 0.07735254, d: 0.01383642, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "shoulder_pitch -> wrist_2_joint", master: shoulder_pitch, slave: wrist_2_joint, k: -0.01231426, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> wrist_2_joint", master: shoulder_pitch, slave: wrist_2_joint, k: 0.03627119, d: -0.01465723, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> wrist_2_joint", master: shoulder_pitch, slave: wrist_2_joint, k: 0.27103714, d: 0.02851511, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> wrist_2_joint", master: shoulder_yaw, slave: wrist_2_joint, k: -0.07287947, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> wrist_2_joint", master: shoulder_yaw, slave: wrist_2_joint, k: 0.05464135, d: -0.05723940, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> wrist_2_joint", master: shoulder_yaw, slave: wrist_2_joint, k: 0.04264816, d: -0.01432418, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> wrist_2_joint", master: upper_arm_roll, slave: wrist_2_joint, k: -0.35756625, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> wrist_2_joint", master: upper_arm_roll, slave: wrist_2_joint, k: -0.06280211, d: -0.31203541, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> wrist_2_joint", master: upper_arm_roll, slave: wrist_2_joint, k: 0.29996781, d: -0.36684060, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> wrist_2_joint", master: elbow_pitch, slave: wrist_2_joint, k: 0.14999684, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> wrist_2_joint", master: elbow_pitch, slave: wrist_2_joint, k: -0.09696020, d: 0.13089724, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> wrist_2_joint", master: elbow_pitch, slave: wrist_2_joint, k: -0.44577577, d: 0.04628331, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> wrist_2_joint", master: forearm_roll, slave: wrist_2_joint, k: -0.27636995, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> wrist_2_joint", master: forearm_roll, slave: wrist_2_joint, k: -0.21998207, d: -0.27332988, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> wrist_2_joint", master: forearm_roll, slave: wrist_2_joint, k: 0.35079749, d: -0.49089215, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> wrist_2_joint", master: wrist_pitch, slave: wrist_2_joint, k: 0.02601165, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> wrist_2_joint", master: wrist_pitch, slave: wrist_2_joint, k: 0.19781621, d: 0.01815613, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> wrist_2_joint", master: wrist_pitch, slave: wrist_2_joint, k: 0.35962228, d: 0.15623184, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> wrist_2_joint", master: wrist_yaw, slave: wrist_2_joint, k: -0.04269375, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> wrist_2_joint", master: wrist_yaw, slave: wrist_2_joint, k: 0.16229766, d: -0.01241819, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> wrist_2_joint", master: wrist_yaw, slave: wrist_2_joint, k: 0.18622037, d: 0.03478879, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> wrist_3_joint", master: shoulder_pitch, slave: wrist_3_joint, k: -0.17844421, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> wrist_3_joint", master: shoulder_pitch, slave: wrist_3_joint, k: -0.17058058, d: -0.21239597, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> wrist_3_joint", master: shoulder_pitch, slave: wrist_3_joint, k: 0.23856332, d: -0.41543214, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> wrist_3_joint", master: shoulder_yaw, slave: wrist_3_joint, k: 0.21877224, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> wrist_3_joint", master: shoulder_yaw, slave: wrist_3_joint, k: 0.22664791, d: 0.17182331, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> wrist_3_joint", master: shoulder_yaw, slave: wrist_3_joint, k: 0.17849925, d: 0.34983216, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> wrist_3_joint", master: upper_arm_roll, slave: wrist_3_joint, k: 0.72875277, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> wrist_3_joint", master: upper_arm_roll, slave: wrist_3_joint, k: 0.66950389, d: 0.63595676, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> wrist_3_joint", master: upper_arm_roll, slave: wrist_3_joint, k: 0.34141237, d: 1.22020913, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> wrist_3_joint", master: elbow_pitch, slave: wrist_3_joint, k: 0.18482883, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> wrist_3_joint", master: elbow_pitch, slave: wrist_3_joint, k: 0.04722364, d: 0.16129396, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> wrist_3_joint", master: elbow_pitch, slave: wrist_3_joint, k: 0.02970498, d: 0.20250446, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> wrist_3_joint", master: forearm_roll, slave: wrist_3_joint, k: -0.66967847, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> wrist_3_joint", master: forearm_roll, slave: wrist_3_joint, k: -0.47650117, d: -0.66231201, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> wrist_3_joint", master: forearm_roll, slave: wrist_3_joint, k: -0.47499554, d: -1.13357166, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> wrist_3_joint", master: wrist_pitch, slave: wrist_3_joint, k: 0.02776331, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> wrist_3_joint", master: wrist_pitch, slave: wrist_3_joint, k: -0.22492612, d: 0.01937879, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> wrist_3_joint", master: wrist_pitch, slave: wrist_3_joint, k: -0.22760366, d: -0.13761964, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> wrist_3_joint", master: wrist_yaw, slave: wrist_3_joint, k: -0.33946560, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> wrist_3_joint", master: wrist_yaw, slave: wrist_3_joint, k: -0.61098778, d: -0.09873923, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> wrist_3_joint", master: wrist_yaw, slave: wrist_3_joint, k: -0.38466573, d: -0.27645520, q0: 0.23273333, range: [0.23273333, 0.52360000]}
