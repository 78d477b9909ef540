# Synthesised by `teleomap synthesize lingxi5` (docs/mapping.md, "Table synthesis"): Eq. 1 rows
# fitted to posture-consistent targets over the operator's habitual workspace. Regenerate
# rather than edit by hand. Angles in rad.
name: lingxi5_synth
master_model: human_right_arm
slave_model: lingxi5
synthesis: {samples: 2500, seed: 1, segments: 3, scale: 1.3448, limit_margin: 0.05, tip: tool_link, habitual: "/work/main/data/tables/lingxi5_habitual.yaml"}
slave_offset:
  base_yaw: -0.35769131
  shoulder_pitch: -0.69409091
  elbow_pitch: 2.18268609
  wrist_pitch: -0.64528983
  wrist_roll: 0.34276307
rows:
  - {motion: "shoulder_pitch -> base_yaw", master: shoulder_pitch, slave: base_yaw, k: 0.02348110, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> base_yaw", master: shoulder_pitch, slave: base_yaw, k: 0.02557292, d: 0.02794874, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> base_yaw", master: shoulder_pitch, slave: base_yaw, k: -0.02323604, d: 0.05838730, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> base_yaw", master: shoulder_yaw, slave: base_yaw, k: 0.66653257, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> base_yaw", master: shoulder_yaw, slave: base_yaw, k: 0.80866184, d: 0.52349345, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> base_yaw", master: shoulder_yaw, slave: base_yaw, k: 0.59956765, d: 1.15861498, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> base_yaw", master: upper_arm_roll, slave: base_yaw, k: -0.27826152, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> base_yaw", master: upper_arm_roll, slave: base_yaw, k: -0.29009910, d: -0.24282899, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> base_yaw", master: upper_arm_roll, slave: base_yaw, k: -0.11120644, d: -0.49598821, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> base_yaw", master: elbow_pitch, slave: base_yaw, k: -0.13091371, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> base_yaw", master: elbow_pitch, slave: base_yaw, k: -0.18199990, d: -0.11424404, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> base_yaw", master: elbow_pitch, slave: base_yaw, k: -0.17283314, d: -0.27306928, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "wrist_pitch -> base_yaw", master: wrist_pitch, slave: base_yaw, k: 0.04040936, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> base_yaw", master: wrist_pitch, slave: base_yaw, k: 0.05944900, d: 0.02820573, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> base_yaw", master: wrist_pitch, slave: base_yaw, k: 0.06378356, d: 0.06970113, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> base_yaw", master: wrist_yaw, slave: base_yaw, k: 0.03312123, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> base_yaw", master: wrist_yaw, slave: base_yaw, k: 0.05216572, d: 0.00963386, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> base_yaw", master: wrist_yaw, slave: base_yaw, k: 0.03529652, d: 0.02480713, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> shoulder_pitch", master: shoulder_pitch, slave: shoulder_pitch, k: 0.47584590, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> shoulder_pitch", master: shoulder_pitch, slave: shoulder_pitch, k: 0.57940821, d: 0.56638293, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> shoulder_pitch", master: shoulder_pitch, slave: shoulder_pitch, k: 0.03780383, d: 1.25603249, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> shoulder_pitch", master: shoulder_yaw, slave: shoulder_pitch, k: -0.14702281, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> shoulder_pitch", master: shoulder_yaw, slave: shoulder_pitch, k: 0.10564874, d: -0.11547145, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> shoulder_pitch", master: shoulder_yaw, slave: shoulder_pitch, k: 0.26757063, d: -0.03249512, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> shoulder_pitch", master: upper_arm_roll, slave: shoulder_pitch, k: 0.08226908, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> shoulder_pitch", master: upper_arm_roll, slave: shoulder_pitch, k: -0.10477750, d: 0.07179332, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> shoulder_pitch", master: upper_arm_roll, slave: shoulder_pitch, k: -0.26312250, d: -0.01964230, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> shoulder_pitch", master: elbow_pitch, slave: shoulder_pitch, k: 0.26750397, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> shoulder_pitch", master: elbow_pitch, slave: shoulder_pitch, k: 0.20790547, d: 0.23344179, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> shoulder_pitch", master: elbow_pitch, slave: shoulder_pitch, k: 0.03439442, d: 0.41487397, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> shoulder_pitch", master: forearm_roll, slave: shoulder_pitch, k: -0.02117531, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> shoulder_pitch", master: forearm_roll, slave: shoulder_pitch, k: -0.02254267, d: -0.02094238, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> shoulder_pitch", master: forearm_roll, slave: shoulder_pitch, k: 0.04441270, d: -0.04323709, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> shoulder_pitch", master: wrist_pitch, slave: shoulder_pitch, k: 0.02098326, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> shoulder_pitch", master: wrist_pitch, slave: shoulder_pitch, k: 0.03057618, d: 0.01464632, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> shoulder_pitch", master: wrist_pitch, slave: shoulder_pitch, k: 0.01750006, d: 0.03598849, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "shoulder_pitch -> elbow_pitch", master: shoulder_pitch, slave: elbow_pitch, k: -0.75386876, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> elbow_pitch", master: shoulder_pitch, slave: elbow_pitch, k: -0.65014882, d: -0.89730393, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> elbow_pitch", master: shoulder_pitch, slave: elbow_pitch, k: 0.30697711, d: -1.67115360, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> elbow_pitch", master: shoulder_yaw, slave: elbow_pitch, k: 0.38574527, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> elbow_pitch", master: shoulder_yaw, slave: elbow_pitch, k: -0.07249723, d: 0.30296362, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> elbow_pitch", master: shoulder_yaw, slave: elbow_pitch, k: -0.32791166, d: 0.24602443, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> elbow_pitch", master: upper_arm_roll, slave: elbow_pitch, k: -0.10323267, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> elbow_pitch", master: upper_arm_roll, slave: elbow_pitch, k: 0.05640038, d: -0.09008750, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> elbow_pitch", master: upper_arm_roll, slave: elbow_pitch, k: 0.27245944, d: -0.04086888, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> elbow_pitch", master: elbow_pitch, slave: elbow_pitch, k: -0.22587359, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> elbow_pitch", master: elbow_pitch, slave: elbow_pitch, k: -0.02980118, d: -0.19711235, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> elbow_pitch", master: elbow_pitch, slave: elbow_pitch, k: 0.22608795, d: -0.22311884, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> elbow_pitch", master: forearm_roll, slave: elbow_pitch, k: 0.03685364, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> elbow_pitch", master: forearm_roll, slave: elbow_pitch, k: 0.10622025, d: 0.03644825, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> elbow_pitch", master: forearm_roll, slave: elbow_pitch, k: -0.01109076, d: 0.14150007, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> elbow_pitch", master: wrist_pitch, slave: elbow_pitch, k: -0.07425975, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> elbow_pitch", master: wrist_pitch, slave: elbow_pitch, k: -0.07497993, d: -0.05183331, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> elbow_pitch", master: wrist_pitch, slave: elbow_pitch, k: -0.00040548, d: -0.10416930, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "shoulder_pitch -> wrist_pitch", master: shoulder_pitch, slave: wrist_pitch, k: 0.33397655, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> wrist_pitch", master: shoulder_pitch, slave: wrist_pitch, k: 0.45992654, d: 0.39752075, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> wrist_pitch", master: shoulder_pitch, slave: wrist_pitch, k: 0.08018224, d: 0.94495542, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> wrist_pitch", master: shoulder_yaw, slave: wrist_pitch, k: -0.17181292, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> wrist_pitch", master: shoulder_yaw, slave: wrist_pitch, k: -0.10242416, d: -0.13494155, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> wrist_pitch", master: shoulder_yaw, slave: wrist_pitch, k: 0.00418515, d: -0.21538530, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> wrist_pitch", master: upper_arm_roll, slave: wrist_pitch, k: -0.06721524, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> wrist_pitch", master: upper_arm_roll, slave: wrist_pitch, k: -0.07164938, d: -0.05865636, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> wrist_pitch", master: upper_arm_roll, slave: wrist_pitch, k: -0.02533182, d: -0.12118224, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> wrist_pitch", master: elbow_pitch, slave: wrist_pitch, k: 0.14866509, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> wrist_pitch", master: elbow_pitch, slave: wrist_pitch, k: 0.12144366, d: 0.12973507, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> wrist_pitch", master: elbow_pitch, slave: wrist_pitch, k: 0.34420509, d: 0.23571491, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> wrist_pitch", master: forearm_roll, slave: wrist_pitch, k: -0.08758821, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> wrist_pitch", master: forearm_roll, slave: wrist_pitch, k: -0.26866755, d: -0.08662474, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> wrist_pitch", master: forearm_roll, slave: wrist_pitch, k: -0.21213859, d: -0.35233694, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> wrist_pitch", master: wrist_pitch, slave: wrist_pitch, k: 0.17124463, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> wrist_pitch", master: wrist_pitch, slave: wrist_pitch, k: 0.18678995, d: 0.11952875, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> wrist_pitch", master: wrist_pitch, slave: wrist_pitch, k: 0.07746772, d: 0.24990813, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> wrist_pitch", master: wrist_yaw, slave: wrist_pitch, k: -0.24593889, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> wrist_pitch", master: wrist_yaw, slave: wrist_pitch, k: -0.24417396, d: -0.07153542, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> wrist_pitch", master: wrist_yaw, slave: wrist_pitch, k: -0.28507419, d: -0.14255749, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> wrist_roll", master: shoulder_pitch, slave: wrist_roll, k: 0.17036972, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> wrist_roll", master: shoulder_pitch, slave: wrist_roll, k: 0.01151203, d: 0.20278519, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> wrist_roll", master: shoulder_pitch, slave: wrist_roll, k: 0.09882834, d: 0.21648756, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> wrist_roll", master: shoulder_yaw, slave: wrist_roll, k: -0.19680385, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> wrist_roll", master: shoulder_yaw, slave: wrist_roll, k: -0.20182333, d: -0.15456938, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> wrist_roll", master: shoulder_yaw, slave: wrist_roll, k: -0.06481161, d: -0.31308105, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> wrist_roll", master: upper_arm_roll, slave: wrist_roll, k: -0.08441664, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> wrist_roll", master: upper_arm_roll, slave: wrist_roll, k: -0.33489445, d: -0.07366742, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> wrist_roll", master: upper_arm_roll, slave: wrist_roll, k: -0.21322042, d: -0.36591795, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> wrist_roll", master: elbow_pitch, slave: wrist_roll, k: 0.13997678, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> wrist_roll", master: elbow_pitch, slave: wrist_roll, k: -0.00560811, d: 0.12215307, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> wrist_roll", master: elbow_pitch, slave: wrist_roll, k: 0.29017597, d: 0.11725905, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> wrist_roll", master: forearm_roll, slave: wrist_roll, k: 0.50426937, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> wrist_roll", master: forearm_roll, slave: wrist_roll, k: 0.76948438, d: 0.49872241, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> wrist_roll", master: forearm_roll, slave: wrist_roll, k: 0.71134654, d: 1.25974246, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> wrist_roll", master: wrist_pitch, slave: wrist_roll, k: 0.01975133, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> wrist_roll", master: wrist_pitch, slave: wrist_roll, k: 0.04767321, d: 0.01378643, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> wrist_roll", master: wrist_pitch, slave: wrist_roll, k: -0.19609056, d: 0.04706233, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> wrist_roll", master: wrist_yaw, slave: wrist_roll, k: -0.39983210, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> wrist_roll", master: wrist_yaw, slave: wrist_roll, k: -0.45011901, d: -0.11629783, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> wrist_roll", master: wrist_yaw, slave: wrist_roll, k: -0.40050162, d: -0.24722245, q0: 0.23273333, range: [0.23273333, 0.52360000]}
