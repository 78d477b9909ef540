# Synthesised by `teleomap synthesize ur5` (docs/mapping.md, "Table synthesis"): Eq. 1 rows
# fitted to posture-consistent targets over the operator's habitual workspace. Regenerate
# rather than edit by hand. Angles in rad.
name: ur5_synth
master_model: human_right_arm
slave_model: ur5
synthesis: {samples: 2500, seed: 1, segments: 3, scale: 1.0045, limit_margin: 0.05, tip: tool0, habitual: "/work/main/data/tables/ur5_habitual.yaml"}
slave_offset:
  shoulder_pan_joint: 3.61242540
  shoulder_lift_joint: 0.64447822
  elbow_joint: -2.20800348
  wrist_1_joint: -2.22196309
  wrist_2_joint: -1.86536328
  wrist_3_joint: 1.76224926
rows:
  - {motion: "shoulder_pitch -> shoulder_pan_joint", master: shoulder_pitch, slave: shoulder_pan_joint, k: -0.14530480, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> shoulder_pan_joint", master: shoulder_pitch, slave: shoulder_pan_joint, k: -0.08942415, d: -0.17295128, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> shoulder_pan_joint", master: shoulder_pitch, slave: shoulder_pan_joint, k: 0.18478917, d: -0.27938975, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> shoulder_pan_joint", master: shoulder_yaw, slave: shoulder_pan_joint, k: -0.62605069, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> shoulder_pan_joint", master: shoulder_yaw, slave: shoulder_pan_joint, k: -0.92242952, d: -0.49169906, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> shoulder_pan_joint", master: shoulder_yaw, slave: shoulder_pan_joint, k: -0.77973598, d: -1.21617350, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> shoulder_pan_joint", master: upper_arm_roll, slave: shoulder_pan_joint, k: 0.30210608, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> shoulder_pan_joint", master: upper_arm_roll, slave: shoulder_pan_joint, k: 0.20452698, d: 0.26363729, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> shoulder_pan_joint", master: upper_arm_roll, slave: shoulder_pan_joint, k: 0.07451916, d: 0.44212075, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> shoulder_pan_joint", master: elbow_pitch, slave: shoulder_pan_joint, k: 0.06658688, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> shoulder_pan_joint", master: elbow_pitch, slave: shoulder_pan_joint, k: 0.14782041, d: 0.05810815, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> shoulder_pan_joint", master: elbow_pitch, slave: shoulder_pan_joint, k: 0.16626500, d: 0.18710609, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> shoulder_pan_joint", master: forearm_roll, slave: shoulder_pan_joint, k: 0.02369691, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> shoulder_pan_joint", master: forearm_roll, slave: shoulder_pan_joint, k: 0.01463373, d: 0.02343624, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> shoulder_pan_joint", master: forearm_roll, slave: shoulder_pan_joint, k: 0.01415956, d: 0.03790900, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> shoulder_pan_joint", master: wrist_pitch, slave: shoulder_pan_joint, k: -0.01230065, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> shoulder_pan_joint", master: wrist_pitch, slave: shoulder_pan_joint, k: -0.02255248, d: -0.00858585, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> shoulder_pan_joint", master: wrist_pitch, slave: shoulder_pan_joint, k: -0.03050237, d: -0.02432749, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "shoulder_pitch -> shoulder_lift_joint", master: shoulder_pitch, slave: shoulder_lift_joint, k: -0.52970148, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> shoulder_lift_joint", master: shoulder_pitch, slave: shoulder_lift_joint, k: -0.43827113, d: -0.63048537, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> shoulder_lift_joint", master: shoulder_pitch, slave: shoulder_lift_joint, k: -0.18256926, d: -1.15214435, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> shoulder_lift_joint", master: shoulder_yaw, slave: shoulder_lift_joint, k: 0.08984576, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> shoulder_lift_joint", master: shoulder_yaw, slave: shoulder_lift_joint, k: -0.18017393, d: 0.07056470, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> shoulder_lift_joint", master: shoulder_yaw, slave: shoulder_lift_joint, k: -0.61810087, d: -0.07094358, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> shoulder_lift_joint", master: upper_arm_roll, slave: shoulder_lift_joint, k: -0.02519206, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> shoulder_lift_joint", master: upper_arm_roll, slave: shoulder_lift_joint, k: 0.00413400, d: -0.02198422, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> shoulder_lift_joint", master: upper_arm_roll, slave: shoulder_lift_joint, k: 0.07666552, d: -0.01837662, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> shoulder_lift_joint", master: elbow_pitch, slave: shoulder_lift_joint, k: -0.31865630, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> shoulder_lift_joint", master: elbow_pitch, slave: shoulder_lift_joint, k: -0.33440716, d: -0.27808073, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> shoulder_lift_joint", master: elbow_pitch, slave: shoulder_lift_joint, k: -0.16964609, d: -0.56990671, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> shoulder_lift_joint", master: forearm_roll, slave: shoulder_lift_joint, k: -0.01739039, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> shoulder_lift_joint", master: forearm_roll, slave: shoulder_lift_joint, k: -0.00194297, d: -0.01719910, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> shoulder_lift_joint", master: forearm_roll, slave: shoulder_lift_joint, k: -0.05232124, d: -0.01912069, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> shoulder_lift_joint", master: wrist_pitch, slave: shoulder_lift_joint, k: -0.01399430, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> shoulder_lift_joint", master: wrist_pitch, slave: shoulder_lift_joint, k: -0.02837339, d: -0.00976802, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> shoulder_lift_joint", master: wrist_pitch, slave: shoulder_lift_joint, k: -0.05674360, d: -0.02957264, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> shoulder_lift_joint", master: wrist_yaw, slave: shoulder_lift_joint, k: 0.09336118, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> shoulder_lift_joint", master: wrist_yaw, slave: shoulder_lift_joint, k: 0.03282384, d: 0.02715566, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> shoulder_lift_joint", master: wrist_yaw, slave: shoulder_lift_joint, k: 0.03628388, d: 0.03670301, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> elbow_joint", master: shoulder_pitch, slave: elbow_joint, k: 0.91235619, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> elbow_joint", master: shoulder_pitch, slave: elbow_joint, k: 0.33588897, d: 1.08594604, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> elbow_joint", master: shoulder_pitch, slave: elbow_joint, k: 0.07190217, d: 1.48574307, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> elbow_joint", master: shoulder_yaw, slave: elbow_joint, k: -0.33972451, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> elbow_joint", master: shoulder_yaw, slave: elbow_joint, k: 0.13877820, d: -0.26681900, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> elbow_joint", master: shoulder_yaw, slave: elbow_joint, k: 0.86685257, d: -0.15782286, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> elbow_joint", master: upper_arm_roll, slave: elbow_joint, k: 0.00200925, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> elbow_joint", master: upper_arm_roll, slave: elbow_joint, k: 0.08252628, d: 0.00175340, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> elbow_joint", master: upper_arm_roll, slave: elbow_joint, k: -0.09978238, d: 0.07377116, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> elbow_joint", master: elbow_pitch, slave: elbow_joint, k: 0.35355092, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> elbow_joint", master: elbow_pitch, slave: elbow_joint, k: 0.27338630, d: 0.30853210, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> elbow_joint", master: elbow_pitch, slave: elbow_joint, k: -0.07204404, d: 0.54710721, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> elbow_joint", master: forearm_roll, slave: elbow_joint, k: 0.01943377, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> elbow_joint", master: forearm_roll, slave: elbow_joint, k: 0.01973766, d: 0.01922000, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> elbow_joint", master: forearm_roll, slave: elbow_joint, k: 0.07113230, d: 0.03874054, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> elbow_joint", master: wrist_pitch, slave: elbow_joint, k: 0.03949390, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> elbow_joint", master: wrist_pitch, slave: elbow_joint, k: 0.03563447, d: 0.02756674, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> elbow_joint", master: wrist_pitch, slave: elbow_joint, k: 0.05450217, d: 0.05243960, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> elbow_joint", master: wrist_yaw, slave: elbow_joint, k: -0.12200866, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> elbow_joint", master: wrist_yaw, slave: elbow_joint, k: -0.03060405, d: -0.03548825, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> elbow_joint", master: wrist_yaw, slave: elbow_joint, k: -0.09187709, d: -0.04438995, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> wrist_1_joint", master: shoulder_pitch, slave: wrist_1_joint, k: -0.46124087, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> wrist_1_joint", master: shoulder_pitch, slave: wrist_1_joint, k: 0.21371108, d: -0.54899906, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> wrist_1_joint", master: shoulder_pitch, slave: wrist_1_joint, k: -0.02467414, d: -0.29462616, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> wrist_1_joint", master: shoulder_yaw, slave: wrist_1_joint, k: 0.17605997, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> wrist_1_joint", master: shoulder_yaw, slave: wrist_1_joint, k: -0.07760143, d: 0.13827718, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> wrist_1_joint", master: shoulder_yaw, slave: wrist_1_joint, k: 0.19223581, d: 0.07732916, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> wrist_1_joint", master: upper_arm_roll, slave: wrist_1_joint, k: 0.10671788, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> wrist_1_joint", master: upper_arm_roll, slave: wrist_1_joint, k: 0.22812518, d: 0.09312892, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> wrist_1_joint", master: upper_arm_roll, slave: wrist_1_joint, k: 0.57367509, d: 0.29220570, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> wrist_1_joint", master: elbow_pitch, slave: wrist_1_joint, k: -0.20540639, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> wrist_1_joint", master: elbow_pitch, slave: wrist_1_joint, k: -0.01917978, d: -0.17925131, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> wrist_1_joint", master: elbow_pitch, slave: wrist_1_joint, k: 0.21269491, d: -0.19598887, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> wrist_1_joint", master: forearm_roll, slave: wrist_1_joint, k: 0.16282354, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> wrist_1_joint", master: forearm_roll, slave: wrist_1_joint, k: -0.04592273, d: 0.16103249, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> wrist_1_joint", master: forearm_roll, slave: wrist_1_joint, k: 0.04979250, d: 0.11561491, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> wrist_1_joint", master: wrist_pitch, slave: wrist_1_joint, k: -0.12174721, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> wrist_1_joint", master: wrist_pitch, slave: wrist_1_joint, k: -0.05281107, d: -0.08497955, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> wrist_1_joint", master: wrist_pitch, slave: wrist_1_joint, k: 0.04645815, d: -0.12184168, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> wrist_1_joint", master: wrist_yaw, slave: wrist_1_joint, k: 0.11219712, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> wrist_1_joint", master: wrist_yaw, slave: wrist_1_joint, k: 0.11944513, d: 0.03263440, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> wrist_1_joint", master: wrist_yaw, slave: wrist_1_joint, k: 0.31740695, d: 0.06737701, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> wrist_2_joint", master: shoulder_pitch, slave: wrist_2_joint, k: 0.11519607, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> wrist_2_joint", master: shoulder_pitch, slave: wrist_2_joint, k: 0.12341115, d: 0.13711390, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> wrist_2_joint", master: shoulder_pitch, slave: wrist_2_joint, k: -0.30314385, d: 0.28400593, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> wrist_2_joint", master: shoulder_yaw, slave: wrist_2_joint, k: -0.09668564, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> wrist_2_joint", master: shoulder_yaw, slave: wrist_2_joint, k: 0.42264708, d: -0.07593673, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> wrist_2_joint", master: shoulder_yaw, slave: wrist_2_joint, k: 0.06064588, d: 0.25600951, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> wrist_2_joint", master: upper_arm_roll, slave: wrist_2_joint, k: 0.22764956, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> wrist_2_joint", master: upper_arm_roll, slave: wrist_2_joint, k: 0.35973354, d: 0.19866172, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> wrist_2_joint", master: upper_arm_roll, slave: wrist_2_joint, k: 0.54234591, d: 0.51258846, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> wrist_2_joint", master: elbow_pitch, slave: wrist_2_joint, k: 0.12822665, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> wrist_2_joint", master: elbow_pitch, slave: wrist_2_joint, k: 0.00250774, d: 0.11189913, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> wrist_2_joint", master: elbow_pitch, slave: wrist_2_joint, k: 0.10271469, d: 0.11408754, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> wrist_2_joint", master: forearm_roll, slave: wrist_2_joint, k: -0.01851164, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> wrist_2_joint", master: forearm_roll, slave: wrist_2_joint, k: 0.03966874, d: -0.01830801, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> wrist_2_joint", master: forearm_roll, slave: wrist_2_joint, k: -0.11915048, d: 0.02092437, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> wrist_2_joint", master: wrist_pitch, slave: wrist_2_joint, k: -0.20948822, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> wrist_2_joint", master: wrist_pitch, slave: wrist_2_joint, k: -0.25145244, d: -0.14622278, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> wrist_2_joint", master: wrist_pitch, slave: wrist_2_joint, k: -0.26760437, d: -0.32173658, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> wrist_2_joint", master: wrist_yaw, slave: wrist_2_joint, k: -0.03069475, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> wrist_2_joint", master: wrist_yaw, slave: wrist_2_joint, k: -0.07391005, d: -0.00892808, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> wrist_2_joint", master: wrist_yaw, slave: wrist_2_joint, k: -0.06781142, d: -0.03042605, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> wrist_3_joint", master: shoulder_pitch, slave: wrist_3_joint, k: -0.13002489, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> wrist_3_joint", master: shoulder_pitch, slave: wrist_3_joint, k: -0.19456545, d: -0.15476413, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> wrist_3_joint", master: shoulder_pitch, slave: wrist_3_joint, k: -0.48169887, d: -0.38634866, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> wrist_3_joint", master: shoulder_yaw, slave: wrist_3_joint, k: -0.33098441, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> wrist_3_joint", master: shoulder_yaw, slave: wrist_3_joint, k: -0.20444495, d: -0.25995455, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> wrist_3_joint", master: shoulder_yaw, slave: wrist_3_joint, k: -0.44986130, d: -0.42052524, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> wrist_3_joint", master: upper_arm_roll, slave: wrist_3_joint, k: -0.40129066, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> wrist_3_joint", master: upper_arm_roll, slave: wrist_3_joint, k: -0.89615106, d: -0.35019216, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> wrist_3_joint", master: upper_arm_roll, slave: wrist_3_joint, k: -0.64454120, d: -1.13223149, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> wrist_3_joint", master: elbow_pitch, slave: wrist_3_joint, k: -0.14133438, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> wrist_3_joint", master: elbow_pitch, slave: wrist_3_joint, k: -0.32551386, d: -0.12333780, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> wrist_3_joint", master: elbow_pitch, slave: wrist_3_joint, k: -0.25489765, d: -0.40740289, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> wrist_3_joint", master: forearm_roll, slave: wrist_3_joint, k: 0.64789049, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> wrist_3_joint", master: forearm_roll, slave: wrist_3_joint, k: 0.77107167, d: 0.64076369, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> wrist_3_joint", master: forearm_roll, slave: wrist_3_joint, k: 0.66416419, d: 1.40335357, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> wrist_3_joint", master: wrist_pitch, slave: wrist_3_joint, k: 0.00955703, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> wrist_3_joint", master: wrist_pitch, slave: wrist_3_joint, k: -0.05653488, d: 0.00667081, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> wrist_3_joint", master: wrist_pitch, slave: wrist_3_joint, k: -0.11548439, d: -0.03279054, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> wrist_3_joint", master: wrist_yaw, slave: wrist_3_joint, k: -0.03400020, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> wrist_3_joint", master: wrist_yaw, slave: wrist_3_joint, k: 0.08873738, d: -0.00988953, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> wrist_3_joint", master: wrist_yaw, slave: wrist_3_joint, k: 0.01546634, d: 0.01592122, q0: 0.23273333, range: [0.23273333, 0.52360000]}
