# Synthesised by `teleomap synthesize lingxi5` (docs/mapping.md, "Table synthesis"): Eq. 1 rows
# fitted to posture-consistent targets over the operator's habitual workspace. Regenerate
# rather than edit by hand. Angles in rad.
name: lingxi5_synth
master_model: human_right_arm
slave_model: lingxi5
synthesis: {samples: 2500, seed: 1, segments: 3, natural: 1, scale: 1.3448, limit_margin: 0.05, tip: tool_link, habitual: lingxi5_habitual}
slave_offset:
  base_yaw: -0.22881889
  shoulder_pitch: -1.11996720
  elbow_pitch: 2.58039681
  wrist_pitch: -0.74074075
  wrist_roll: 0.42634704
rows:
  - {motion: "shoulder_yaw -> base_yaw", master: shoulder_yaw, slave: base_yaw, k: 0.68852162, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> base_yaw", master: shoulder_yaw, slave: base_yaw, k: 0.75770601, d: 0.54076362, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> base_yaw", master: shoulder_yaw, slave: base_yaw, k: 0.69355364, d: 1.13586452, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> base_yaw", master: upper_arm_roll, slave: base_yaw, k: -0.35932117, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> base_yaw", master: upper_arm_roll, slave: base_yaw, k: -0.36291020, d: -0.31356687, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> base_yaw", master: upper_arm_roll, slave: base_yaw, k: -0.19026875, d: -0.63026577, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> base_yaw", master: elbow_pitch, slave: base_yaw, k: -0.15081904, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> base_yaw", master: elbow_pitch, slave: base_yaw, k: -0.20533592, d: -0.13161475, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> base_yaw", master: elbow_pitch, slave: base_yaw, k: -0.24554897, d: -0.31080456, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "wrist_pitch -> base_yaw", master: wrist_pitch, slave: base_yaw, k: 0.06884521, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> base_yaw", master: wrist_pitch, slave: base_yaw, k: 0.08165578, d: 0.04805395, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> base_yaw", master: wrist_pitch, slave: base_yaw, k: 0.08807871, d: 0.10504969, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> base_yaw", master: wrist_yaw, slave: base_yaw, k: 0.04655706, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> base_yaw", master: wrist_yaw, slave: base_yaw, k: 0.05301458, d: 0.01354190, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> base_yaw", master: wrist_yaw, slave: base_yaw, k: 0.05508645, d: 0.02896207, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> shoulder_pitch", master: shoulder_pitch, slave: shoulder_pitch, k: 0.76181642, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> shoulder_pitch", master: shoulder_pitch, slave: shoulder_pitch, k: 0.76374267, d: 0.90676375, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> shoulder_pitch", master: shoulder_pitch, slave: shoulder_pitch, k: 0.17277017, d: 1.81582025, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> shoulder_pitch", master: shoulder_yaw, slave: shoulder_pitch, k: -0.15383648, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> shoulder_pitch", master: shoulder_yaw, slave: shoulder_pitch, k: 0.09456326, d: -0.12082289, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> shoulder_pitch", master: shoulder_yaw, slave: shoulder_pitch, k: 0.30332375, d: -0.04655308, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> shoulder_pitch", master: upper_arm_roll, slave: shoulder_pitch, k: 0.11009322, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> shoulder_pitch", master: upper_arm_roll, slave: shoulder_pitch, k: -0.17102387, d: 0.09607446, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> shoulder_pitch", master: upper_arm_roll, slave: shoulder_pitch, k: -0.36756944, d: -0.05317203, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> shoulder_pitch", master: elbow_pitch, slave: shoulder_pitch, k: 0.33787353, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> shoulder_pitch", master: elbow_pitch, slave: shoulder_pitch, k: 0.26561117, d: 0.29485097, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> shoulder_pitch", master: elbow_pitch, slave: shoulder_pitch, k: -0.01658280, d: 0.52664098, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> shoulder_pitch", master: forearm_roll, slave: shoulder_pitch, k: -0.05043416, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> shoulder_pitch", master: forearm_roll, slave: shoulder_pitch, k: -0.00097364, d: -0.04987938, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> shoulder_pitch", master: forearm_roll, slave: shoulder_pitch, k: 0.09652926, d: -0.05084231, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> shoulder_pitch", master: wrist_pitch, slave: shoulder_pitch, k: 0.06774116, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> shoulder_pitch", master: wrist_pitch, slave: shoulder_pitch, k: 0.04856654, d: 0.04728333, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> shoulder_pitch", master: wrist_pitch, slave: shoulder_pitch, k: -0.03258780, d: 0.08118277, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "shoulder_pitch -> elbow_pitch", master: shoulder_pitch, slave: elbow_pitch, k: -1.10098126, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> elbow_pitch", master: shoulder_pitch, slave: elbow_pitch, k: -0.84202590, d: -1.31045994, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> elbow_pitch", master: shoulder_pitch, slave: elbow_pitch, k: 0.18947726, d: -2.31269427, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> elbow_pitch", master: shoulder_yaw, slave: elbow_pitch, k: 0.31420403, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> elbow_pitch", master: shoulder_yaw, slave: elbow_pitch, k: -0.04007490, d: 0.24677527, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> elbow_pitch", master: shoulder_yaw, slave: elbow_pitch, k: -0.35809738, d: 0.21530051, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> elbow_pitch", master: upper_arm_roll, slave: elbow_pitch, k: -0.18061061, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> elbow_pitch", master: upper_arm_roll, slave: elbow_pitch, k: 0.12807670, d: -0.15761249, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> elbow_pitch", master: upper_arm_roll, slave: elbow_pitch, k: 0.41128848, d: -0.04584449, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> elbow_pitch", master: elbow_pitch, slave: elbow_pitch, k: -0.29323630, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> elbow_pitch", master: elbow_pitch, slave: elbow_pitch, k: -0.10278713, d: -0.25589755, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> elbow_pitch", master: elbow_pitch, slave: elbow_pitch, k: 0.29272917, d: -0.34559645, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> elbow_pitch", master: forearm_roll, slave: elbow_pitch, k: 0.11234862, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> elbow_pitch", master: forearm_roll, slave: elbow_pitch, k: 0.07554543, d: 0.11111278, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> elbow_pitch", master: forearm_roll, slave: elbow_pitch, k: -0.04843743, d: 0.18582721, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> elbow_pitch", master: wrist_pitch, slave: elbow_pitch, k: -0.15496528, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> elbow_pitch", master: wrist_pitch, slave: elbow_pitch, k: -0.09971417, d: -0.10816576, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> elbow_pitch", master: wrist_pitch, slave: elbow_pitch, k: 0.11123133, d: -0.17776625, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "shoulder_pitch -> wrist_pitch", master: shoulder_pitch, slave: wrist_pitch, k: 0.47776767, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> wrist_pitch", master: shoulder_pitch, slave: wrist_pitch, k: 0.31240399, d: 0.56867034, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> wrist_pitch", master: shoulder_pitch, slave: wrist_pitch, k: -0.02362905, d: 0.94051402, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> wrist_pitch", master: shoulder_yaw, slave: wrist_pitch, k: -0.07973012, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> wrist_pitch", master: shoulder_yaw, slave: wrist_pitch, k: -0.01288081, d: -0.06261989, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> wrist_pitch", master: shoulder_yaw, slave: wrist_pitch, k: 0.03942309, d: -0.07273645, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> wrist_pitch", master: upper_arm_roll, slave: wrist_pitch, k: 0.10334731, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> wrist_pitch", master: upper_arm_roll, slave: wrist_pitch, k: -0.03436050, d: 0.09018754, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> wrist_pitch", master: upper_arm_roll, slave: wrist_pitch, k: -0.17291853, d: 0.06020235, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> wrist_pitch", master: elbow_pitch, slave: wrist_pitch, k: 0.24409437, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> wrist_pitch", master: elbow_pitch, slave: wrist_pitch, k: 0.16442006, d: 0.21301302, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> wrist_pitch", master: elbow_pitch, slave: wrist_pitch, k: 0.43226839, d: 0.35649692, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> wrist_pitch", master: forearm_roll, slave: wrist_pitch, k: -0.18533487, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> wrist_pitch", master: forearm_roll, slave: wrist_pitch, k: -0.30652989, d: -0.18329619, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> wrist_pitch", master: forearm_roll, slave: wrist_pitch, k: -0.40110783, d: -0.48645425, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> wrist_pitch", master: wrist_pitch, slave: wrist_pitch, k: 0.24984435, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> wrist_pitch", master: wrist_pitch, slave: wrist_pitch, k: 0.21562734, d: 0.17439135, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> wrist_pitch", master: wrist_pitch, slave: wrist_pitch, k: 0.00413975, d: 0.32489924, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> wrist_pitch", master: wrist_yaw, slave: wrist_pitch, k: -0.36958664, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> wrist_pitch", master: wrist_yaw, slave: wrist_pitch, k: -0.29963578, d: -0.10750043, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> wrist_pitch", master: wrist_yaw, slave: wrist_pitch, k: -0.32337187, d: -0.19465449, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> wrist_roll", master: shoulder_pitch, slave: wrist_roll, k: 0.17114142, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> wrist_roll", master: shoulder_pitch, slave: wrist_roll, k: 0.14943535, d: 0.20370371, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> wrist_roll", master: shoulder_pitch, slave: wrist_roll, k: -0.08372884, d: 0.38157145, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> wrist_roll", master: shoulder_yaw, slave: wrist_roll, k: -0.24798408, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> wrist_roll", master: shoulder_yaw, slave: wrist_roll, k: -0.23764336, d: -0.19476624, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> wrist_roll", master: shoulder_yaw, slave: wrist_roll, k: -0.20498181, d: -0.38141090, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> wrist_roll", master: upper_arm_roll, slave: wrist_roll, k: -0.27406389, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> wrist_roll", master: upper_arm_roll, slave: wrist_roll, k: -0.40274779, d: -0.23916586, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> wrist_roll", master: upper_arm_roll, slave: wrist_roll, k: -0.44504584, d: -0.59062961, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> wrist_roll", master: elbow_pitch, slave: wrist_roll, k: 0.17942616, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> wrist_roll", master: elbow_pitch, slave: wrist_roll, k: 0.12946224, d: 0.15657923, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> wrist_roll", master: elbow_pitch, slave: wrist_roll, k: 0.11046822, d: 0.26955662, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> wrist_roll", master: forearm_roll, slave: wrist_roll, k: 0.59080555, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> wrist_roll", master: forearm_roll, slave: wrist_roll, k: 0.79578283, d: 0.58430668, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> wrist_roll", master: forearm_roll, slave: wrist_roll, k: 0.91348977, d: 1.37133590, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> wrist_roll", master: wrist_pitch, slave: wrist_roll, k: 0.05724915, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> wrist_roll", master: wrist_pitch, slave: wrist_roll, k: -0.07418088, d: 0.03995990, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> wrist_roll", master: wrist_pitch, slave: wrist_roll, k: -0.26576304, d: -0.01181835, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> wrist_roll", master: wrist_yaw, slave: wrist_roll, k: -0.56547126, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> wrist_roll", master: wrist_yaw, slave: wrist_roll, k: -0.41485673, d: -0.16447674, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> wrist_roll", master: wrist_yaw, slave: wrist_roll, k: -0.80538010, d: -0.28514473, q0: 0.23273333, range: [0.23273333, 0.52360000]}
