# Synthesised by `teleomap synthesize jaco2` (docs/mapping.md, "Table synthesis"): Eq. 1 rows
# fitted to posture-consistent targets over the operator's habitual workspace. Regenerate
# rather than edit by hand. Angles in rad.
name: jaco2_synth
master_model: human_right_arm
slave_model: jaco2
synthesis: {samples: 2500, seed: 1, segments: 3, natural: 1, scale: 1.0391, limit_margin: 0.05, tip: tool_link, habitual: jaco2_habitual}
slave_offset:
  joint_1: 2.22977059
  joint_2: 5.96358413
  joint_3: 5.01916694
  joint_4: 3.00635396
  joint_5: 1.62605838
  joint_6: 4.18461278
rows:
  - {motion: "shoulder_pitch -> joint_1", master: shoulder_pitch, slave: joint_1, k: 0.38759295, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> joint_1", master: shoulder_pitch, slave: joint_1, k: -0.00043924, d: 0.46133849, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> joint_1", master: shoulder_pitch, slave: joint_1, k: -0.36449267, d: 0.46081568, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> joint_1", master: shoulder_yaw, slave: joint_1, k: 0.56962849, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> joint_1", master: shoulder_yaw, slave: joint_1, k: 0.79226088, d: 0.44738517, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> joint_1", master: shoulder_yaw, slave: joint_1, k: 0.86979446, d: 1.06962540, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> joint_1", master: upper_arm_roll, slave: joint_1, k: -0.29353293, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> joint_1", master: upper_arm_roll, slave: joint_1, k: -0.31585685, d: -0.25615580, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> joint_1", master: upper_arm_roll, slave: joint_1, k: -0.17321003, d: -0.53179290, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> joint_1", master: elbow_pitch, slave: joint_1, k: -0.11460738, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> joint_1", master: elbow_pitch, slave: joint_1, k: -0.27138848, d: -0.10001404, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> joint_1", master: elbow_pitch, slave: joint_1, k: -0.34271211, d: -0.33684572, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> joint_1", master: forearm_roll, slave: joint_1, k: -0.06509638, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> joint_1", master: forearm_roll, slave: joint_1, k: -0.03116734, d: -0.06438032, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> joint_1", master: forearm_roll, slave: joint_1, k: -0.10328920, d: -0.09520482, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> joint_1", master: wrist_pitch, slave: joint_1, k: 0.07675405, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> joint_1", master: wrist_pitch, slave: joint_1, k: 0.04199240, d: 0.05357433, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> joint_1", master: wrist_pitch, slave: joint_1, k: 0.03621520, d: 0.08288502, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "shoulder_pitch -> joint_2", master: shoulder_pitch, slave: joint_2, k: -0.73307968, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> joint_2", master: shoulder_pitch, slave: joint_2, k: -0.82517226, d: -0.87255941, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> joint_2", master: shoulder_pitch, slave: joint_2, k: -0.20689731, d: -1.85473343, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> joint_2", master: shoulder_yaw, slave: joint_2, k: 0.12994178, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> joint_2", master: shoulder_yaw, slave: joint_2, k: -0.10519604, d: 0.10205603, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> joint_2", master: shoulder_yaw, slave: joint_2, k: -0.32913636, d: 0.01943526, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> joint_2", master: upper_arm_roll, slave: joint_2, k: -0.06519942, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> joint_2", master: upper_arm_roll, slave: joint_2, k: 0.15314680, d: -0.05689722, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> joint_2", master: upper_arm_roll, slave: joint_2, k: 0.27490409, d: 0.07674857, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> joint_2", master: elbow_pitch, slave: joint_2, k: -0.38203777, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> joint_2", master: elbow_pitch, slave: joint_2, k: -0.27610856, d: -0.33339163, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> joint_2", master: elbow_pitch, slave: joint_2, k: -0.11449540, d: -0.57434237, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> joint_2", master: forearm_roll, slave: joint_2, k: 0.02744377, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> joint_2", master: forearm_roll, slave: joint_2, k: -0.00762953, d: 0.02714188, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> joint_2", master: forearm_roll, slave: joint_2, k: -0.02966243, d: 0.01959628, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> joint_2", master: wrist_pitch, slave: joint_2, k: -0.09722549, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> joint_2", master: wrist_pitch, slave: joint_2, k: -0.07581056, d: -0.06786339, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> joint_2", master: wrist_pitch, slave: joint_2, k: -0.03495368, d: -0.12077916, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> joint_2", master: wrist_yaw, slave: joint_2, k: 0.11294563, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> joint_2", master: wrist_yaw, slave: joint_2, k: 0.09820164, d: 0.03285212, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> joint_2", master: wrist_yaw, slave: joint_2, k: 0.09919223, d: 0.06141570, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> joint_3", master: shoulder_pitch, slave: joint_3, k: -0.60838708, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> joint_3", master: shoulder_pitch, slave: joint_3, k: -0.62832081, d: -0.72414211, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> joint_3", master: shoulder_pitch, slave: joint_3, k: -0.04085929, d: -1.47201066, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> joint_3", master: shoulder_yaw, slave: joint_3, k: 0.44585817, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> joint_3", master: shoulder_yaw, slave: joint_3, k: 0.23130255, d: 0.35017619, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> joint_3", master: shoulder_yaw, slave: joint_3, k: -0.28792201, d: 0.53184079, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> joint_3", master: upper_arm_roll, slave: joint_3, k: -0.28101125, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> joint_3", master: upper_arm_roll, slave: joint_3, k: -0.07973305, d: -0.24522858, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> joint_3", master: upper_arm_roll, slave: joint_3, k: 0.02223224, d: -0.31480879, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> joint_3", master: elbow_pitch, slave: joint_3, k: -0.19547772, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> joint_3", master: elbow_pitch, slave: joint_3, k: -0.07761718, d: -0.17058689, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> joint_3", master: elbow_pitch, slave: joint_3, k: -0.00143670, d: -0.23832082, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> joint_3", master: forearm_roll, slave: joint_3, k: -0.03761746, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> joint_3", master: forearm_roll, slave: joint_3, k: -0.04469664, d: -0.03720367, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> joint_3", master: forearm_roll, slave: joint_3, k: -0.06377284, d: -0.08140864, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> joint_3", master: wrist_pitch, slave: joint_3, k: -0.14641935, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> joint_3", master: wrist_pitch, slave: joint_3, k: -0.12552599, d: -0.10220071, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> joint_3", master: wrist_pitch, slave: joint_3, k: -0.02933967, d: -0.18981785, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> joint_3", master: wrist_yaw, slave: joint_3, k: 0.13147433, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> joint_3", master: wrist_yaw, slave: joint_3, k: 0.07614196, d: 0.03824150, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> joint_3", master: wrist_yaw, slave: joint_3, k: 0.08356866, d: 0.06038866, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> joint_4", master: shoulder_pitch, slave: joint_4, k: -0.03988755, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> joint_4", master: shoulder_pitch, slave: joint_4, k: 0.36606930, d: -0.04747677, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> joint_4", master: shoulder_pitch, slave: joint_4, k: 0.01565009, d: 0.38824287, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> joint_4", master: shoulder_yaw, slave: joint_4, k: -0.15573002, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> joint_4", master: shoulder_yaw, slave: joint_4, k: -0.05479242, d: -0.12231007, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> joint_4", master: shoulder_yaw, slave: joint_4, k: -0.45544915, d: -0.16534394, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> joint_4", master: upper_arm_roll, slave: joint_4, k: 0.35220257, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> joint_4", master: upper_arm_roll, slave: joint_4, k: 0.18325175, d: 0.30735472, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> joint_4", master: upper_arm_roll, slave: joint_4, k: 0.06383581, d: 0.46727204, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> joint_4", master: elbow_pitch, slave: joint_4, k: 0.22980281, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> joint_4", master: elbow_pitch, slave: joint_4, k: 0.26808119, d: 0.20054125, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> joint_4", master: elbow_pitch, slave: joint_4, k: 0.24806576, d: 0.43448677, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> joint_4", master: forearm_roll, slave: joint_4, k: -0.33074756, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> joint_4", master: forearm_roll, slave: joint_4, k: -0.19316186, d: -0.32710934, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> joint_4", master: forearm_roll, slave: joint_4, k: -0.36807095, d: -0.51814642, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> joint_4", master: wrist_pitch, slave: joint_4, k: -0.53623487, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> joint_4", master: wrist_pitch, slave: joint_4, k: -0.24928705, d: -0.37429194, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> joint_4", master: wrist_pitch, slave: joint_4, k: -0.24843223, d: -0.54829430, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> joint_4", master: wrist_yaw, slave: joint_4, k: -0.22115015, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> joint_4", master: wrist_yaw, slave: joint_4, k: -0.34441652, d: -0.06432521, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> joint_4", master: wrist_yaw, slave: joint_4, k: -0.26393156, d: -0.16450449, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> joint_5", master: shoulder_pitch, slave: joint_5, k: -0.60879627, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> joint_5", master: shoulder_pitch, slave: joint_5, k: -0.44995502, d: -0.72462916, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> joint_5", master: shoulder_pitch, slave: joint_5, k: 0.56826524, d: -1.26019507, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> joint_5", master: shoulder_yaw, slave: joint_5, k: 0.21802327, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> joint_5", master: shoulder_yaw, slave: joint_5, k: 0.12600256, d: 0.17123507, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> joint_5", master: shoulder_yaw, slave: joint_5, k: 0.34103848, d: 0.27019725, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> joint_5", master: upper_arm_roll, slave: joint_5, k: -0.21452657, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> joint_5", master: upper_arm_roll, slave: joint_5, k: 0.01093834, d: -0.18720975, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> joint_5", master: upper_arm_roll, slave: joint_5, k: 0.22763978, d: -0.17766424, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> joint_5", master: elbow_pitch, slave: joint_5, k: -0.30230010, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> joint_5", master: elbow_pitch, slave: joint_5, k: -0.00431741, d: -0.26380722, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> joint_5", master: elbow_pitch, slave: joint_5, k: 0.65928806, d: -0.26757488, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> joint_5", master: forearm_roll, slave: joint_5, k: -0.00364131, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> joint_5", master: forearm_roll, slave: joint_5, k: 0.16232923, d: -0.00360126, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> joint_5", master: forearm_roll, slave: joint_5, k: 0.05783198, d: 0.15694235, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> joint_5", master: wrist_pitch, slave: joint_5, k: 0.12912860, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> joint_5", master: wrist_pitch, slave: joint_5, k: 0.37257661, d: 0.09013176, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> joint_5", master: wrist_pitch, slave: joint_5, k: 0.43921450, d: 0.35019024, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> joint_5", master: wrist_yaw, slave: joint_5, k: -0.17856416, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> joint_5", master: wrist_yaw, slave: joint_5, k: -0.12309514, d: -0.05193836, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> joint_5", master: wrist_yaw, slave: joint_5, k: 0.03506746, d: -0.08774263, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> joint_6", master: shoulder_pitch, slave: joint_6, k: -0.56307450, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> joint_6", master: shoulder_pitch, slave: joint_6, k: -0.42786535, d: -0.67020812, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> joint_6", master: shoulder_pitch, slave: joint_6, k: -1.11173566, d: -1.17948146, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> joint_6", master: shoulder_yaw, slave: joint_6, k: 0.35931457, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> joint_6", master: shoulder_yaw, slave: joint_6, k: 0.04576348, d: 0.28220500, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> joint_6", master: shoulder_yaw, slave: joint_6, k: -0.29467185, d: 0.31814755, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> joint_6", master: upper_arm_roll, slave: joint_6, k: -0.16070477, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> joint_6", master: upper_arm_roll, slave: joint_6, k: -0.03962155, d: -0.14024137, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> joint_6", master: upper_arm_roll, slave: joint_6, k: -0.06657183, d: -0.17481769, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> joint_6", master: elbow_pitch, slave: joint_6, k: -0.55695084, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> joint_6", master: elbow_pitch, slave: joint_6, k: -0.57064588, d: -0.48603244, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> joint_6", master: elbow_pitch, slave: joint_6, k: -0.59802768, d: -0.98401607, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> joint_6", master: forearm_roll, slave: joint_6, k: -0.03675582, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> joint_6", master: forearm_roll, slave: joint_6, k: -0.22884117, d: -0.03635151, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> joint_6", master: forearm_roll, slave: joint_6, k: -0.28929061, d: -0.26267543, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> joint_6", master: wrist_pitch, slave: joint_6, k: 0.19022345, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> joint_6", master: wrist_pitch, slave: joint_6, k: 0.15492130, d: 0.13277597, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> joint_6", master: wrist_pitch, slave: joint_6, k: 0.08497071, d: 0.24091103, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> joint_6", master: wrist_yaw, slave: joint_6, k: 0.36209748, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> joint_6", master: wrist_yaw, slave: joint_6, k: 0.73817493, d: 0.10532209, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> joint_6", master: wrist_yaw, slave: joint_6, k: 0.74444619, d: 0.32003256, q0: 0.23273333, range: [0.23273333, 0.52360000]}
