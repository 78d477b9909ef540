# Synthesised by `teleomap synthesize jaco2` (docs/mapping.md, "Table synthesis"): Eq. 1 rows
# fitted to posture-consistent targets over the operator's habitual workspace. Regenerate
# rather than edit by hand. Angles in rad.
name: jaco2_synth
master_model: human_right_arm
slave_model: jaco2
synthesis: {samples: 6000, seed: 1, segments: 3, natural: 1, scale: 1.0391, centre: shoulder, limit_margin: 0.05, tip: tool_link, habitual: jaco2_habitual}
slave_offset:
  joint_1: 3.29902432
  joint_2: 6.11651148
  joint_3: 3.81712220
  joint_4: 4.76482013
  joint_5: 2.98547211
  joint_6: 5.09725719
rows:
  - {motion: "shoulder_pitch -> joint_1", master: shoulder_pitch, slave: joint_1, k: -0.07974328, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> joint_1", master: shoulder_pitch, slave: joint_1, k: 0.12050163, d: -0.09491567, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> joint_1", master: shoulder_pitch, slave: joint_1, k: 0.39364887, d: 0.04851326, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> joint_1", master: shoulder_yaw, slave: joint_1, k: 0.79863339, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> joint_1", master: shoulder_yaw, slave: joint_1, k: 0.86634916, d: 0.62724520, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> joint_1", master: shoulder_yaw, slave: joint_1, k: 0.69114536, d: 1.30767423, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> joint_1", master: upper_arm_roll, slave: joint_1, k: -0.40534005, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> joint_1", master: upper_arm_roll, slave: joint_1, k: -0.51691686, d: -0.35372592, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> joint_1", master: upper_arm_roll, slave: joint_1, k: -0.39463813, d: -0.80482098, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> joint_1", master: elbow_pitch, slave: joint_1, k: -0.04032235, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> joint_1", master: elbow_pitch, slave: joint_1, k: -0.08372290, d: -0.03518797, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> joint_1", master: elbow_pitch, slave: joint_1, k: -0.31973381, d: -0.10825015, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> joint_1", master: forearm_roll, slave: joint_1, k: 0.08896898, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> joint_1", master: forearm_roll, slave: joint_1, k: 0.02538940, d: 0.08799032, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> joint_1", master: forearm_roll, slave: joint_1, k: -0.01359278, d: 0.11310044, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> joint_1", master: wrist_pitch, slave: joint_1, k: 0.12852098, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> joint_1", master: wrist_pitch, slave: joint_1, k: 0.12539473, d: 0.08970764, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> joint_1", master: wrist_pitch, slave: joint_1, k: 0.14249664, d: 0.17723316, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> joint_1", master: wrist_yaw, slave: joint_1, k: -0.12438727, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> joint_1", master: wrist_yaw, slave: joint_1, k: -0.00587145, d: -0.03618011, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> joint_1", master: wrist_yaw, slave: joint_1, k: -0.01000120, d: -0.03788792, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> joint_2", master: shoulder_pitch, slave: joint_2, k: -0.70655941, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> joint_2", master: shoulder_pitch, slave: joint_2, k: -0.89289115, d: -0.84099325, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> joint_2", master: shoulder_pitch, slave: joint_2, k: -0.22099427, d: -1.90377073, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> joint_2", master: shoulder_yaw, slave: joint_2, k: -0.09419486, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> joint_2", master: shoulder_yaw, slave: joint_2, k: -0.11659884, d: -0.07398047, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> joint_2", master: shoulder_yaw, slave: joint_2, k: -0.24993131, d: -0.16555698, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> joint_2", master: upper_arm_roll, slave: joint_2, k: -0.25247314, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> joint_2", master: upper_arm_roll, slave: joint_2, k: 0.01364543, d: -0.22032438, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> joint_2", master: upper_arm_roll, slave: joint_2, k: 0.19316863, d: -0.20841649, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> joint_2", master: elbow_pitch, slave: joint_2, k: -0.18991451, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> joint_2", master: elbow_pitch, slave: joint_2, k: -0.66132167, d: -0.16573206, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> joint_2", master: elbow_pitch, slave: joint_2, k: -1.18720833, d: -0.74284543, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> joint_2", master: forearm_roll, slave: joint_2, k: 0.00552415, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> joint_2", master: forearm_roll, slave: joint_2, k: 0.02121029, d: 0.00546338, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> joint_2", master: forearm_roll, slave: joint_2, k: -0.07699263, d: 0.02644036, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> joint_2", master: wrist_pitch, slave: joint_2, k: -0.00457941, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> joint_2", master: wrist_pitch, slave: joint_2, k: -0.05875612, d: -0.00319643, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> joint_2", master: wrist_pitch, slave: joint_2, k: -0.13441088, d: -0.04420820, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> joint_2", master: wrist_yaw, slave: joint_2, k: -0.12674571, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> joint_2", master: wrist_yaw, slave: joint_2, k: 0.09410612, d: -0.03686610, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> joint_2", master: wrist_yaw, slave: joint_2, k: 0.09276734, d: -0.00949377, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> joint_3", master: shoulder_pitch, slave: joint_3, k: 0.03531135, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> joint_3", master: shoulder_pitch, slave: joint_3, k: -0.17164665, d: 0.04202989, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> joint_3", master: shoulder_pitch, slave: joint_3, k: -0.23746428, d: -0.16227519, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> joint_3", master: shoulder_yaw, slave: joint_3, k: -0.27681716, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> joint_3", master: shoulder_yaw, slave: joint_3, k: -0.08531641, d: -0.21741169, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> joint_3", master: shoulder_yaw, slave: joint_3, k: -0.14879651, d: -0.28441904, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> joint_3", master: upper_arm_roll, slave: joint_3, k: -0.15146012, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> joint_3", master: upper_arm_roll, slave: joint_3, k: -0.23758411, d: -0.13217389, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> joint_3", master: upper_arm_roll, slave: joint_3, k: -0.37455735, d: -0.33950513, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> joint_3", master: elbow_pitch, slave: joint_3, k: 0.13209204, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> joint_3", master: elbow_pitch, slave: joint_3, k: -0.87788928, d: 0.11527232, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> joint_3", master: elbow_pitch, slave: joint_3, k: -1.24009045, d: -0.65083238, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> joint_3", master: forearm_roll, slave: joint_3, k: -0.09879243, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> joint_3", master: forearm_roll, slave: joint_3, k: -0.13890316, d: -0.09770571, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> joint_3", master: forearm_roll, slave: joint_3, k: -0.21642451, d: -0.23508093, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> joint_3", master: wrist_pitch, slave: joint_3, k: 0.05972393, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> joint_3", master: wrist_pitch, slave: joint_3, k: -0.08158955, d: 0.04168730, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> joint_3", master: wrist_pitch, slave: joint_3, k: -0.29389054, d: -0.01526220, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> joint_3", master: wrist_yaw, slave: joint_3, k: -0.27152797, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> joint_3", master: wrist_yaw, slave: joint_3, k: 0.06717671, d: -0.07897844, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> joint_3", master: wrist_yaw, slave: joint_3, k: 0.03424025, d: -0.05943897, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> joint_4", master: shoulder_pitch, slave: joint_4, k: -0.35641267, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> joint_4", master: shoulder_pitch, slave: joint_4, k: -0.18543828, d: -0.42422568, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> joint_4", master: shoulder_pitch, slave: joint_4, k: -0.68877078, d: -0.64494646, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> joint_4", master: shoulder_yaw, slave: joint_4, k: 0.37567528, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> joint_4", master: shoulder_yaw, slave: joint_4, k: 0.12471423, d: 0.29505467, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> joint_4", master: shoulder_yaw, slave: joint_4, k: 0.25251625, d: 0.39300499, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> joint_4", master: upper_arm_roll, slave: joint_4, k: 0.23132188, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> joint_4", master: upper_arm_roll, slave: joint_4, k: 0.31779747, d: 0.20186642, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> joint_4", master: upper_arm_roll, slave: joint_4, k: 0.38412140, d: 0.47919703, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> joint_4", master: elbow_pitch, slave: joint_4, k: -0.53436439, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> joint_4", master: elbow_pitch, slave: joint_4, k: -0.01057352, d: -0.46632199, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> joint_4", master: elbow_pitch, slave: joint_4, k: 0.02648993, d: -0.47554915, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> joint_4", master: forearm_roll, slave: joint_4, k: -0.24285318, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> joint_4", master: forearm_roll, slave: joint_4, k: -0.14390013, d: -0.24018179, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> joint_4", master: forearm_roll, slave: joint_4, k: -0.25628036, d: -0.38249902, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> joint_4", master: wrist_pitch, slave: joint_4, k: -0.17273086, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> joint_4", master: wrist_pitch, slave: joint_4, k: -0.04805626, d: -0.12056614, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> joint_4", master: wrist_pitch, slave: joint_4, k: 0.10351874, d: -0.15410941, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> joint_4", master: wrist_yaw, slave: joint_4, k: 0.26079650, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> joint_4", master: wrist_yaw, slave: joint_4, k: 0.17349984, d: 0.07585701, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> joint_4", master: wrist_yaw, slave: joint_4, k: 0.17183627, d: 0.12632233, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> joint_5", master: shoulder_pitch, slave: joint_5, k: 0.06949771, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> joint_5", master: shoulder_pitch, slave: joint_5, k: -0.03463376, d: 0.08272072, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> joint_5", master: shoulder_pitch, slave: joint_5, k: 0.18543747, d: 0.04149735, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> joint_5", master: shoulder_yaw, slave: joint_5, k: -0.14031758, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> joint_5", master: shoulder_yaw, slave: joint_5, k: 0.08357237, d: -0.11020517, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> joint_5", master: shoulder_yaw, slave: joint_5, k: 0.09964546, d: -0.04456758, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> joint_5", master: upper_arm_roll, slave: joint_5, k: -0.09502554, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> joint_5", master: upper_arm_roll, slave: joint_5, k: -0.29755380, d: -0.08292543, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> joint_5", master: upper_arm_roll, slave: joint_5, k: -0.10245060, d: -0.34259010, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> joint_5", master: elbow_pitch, slave: joint_5, k: -0.14545768, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> joint_5", master: elbow_pitch, slave: joint_5, k: -0.32130421, d: -0.12693607, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> joint_5", master: elbow_pitch, slave: joint_5, k: -0.02880699, d: -0.40732754, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> joint_5", master: forearm_roll, slave: joint_5, k: 0.02623449, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> joint_5", master: forearm_roll, slave: joint_5, k: 0.13257831, d: 0.02594591, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> joint_5", master: forearm_roll, slave: joint_5, k: 0.33930805, d: 0.15706585, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> joint_5", master: wrist_pitch, slave: joint_5, k: 0.04654289, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> joint_5", master: wrist_pitch, slave: joint_5, k: 0.03903756, d: 0.03248694, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> joint_5", master: wrist_pitch, slave: joint_5, k: 0.10550248, d: 0.05973515, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> joint_5", master: wrist_yaw, slave: joint_5, k: 0.41089849, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> joint_5", master: wrist_yaw, slave: joint_5, k: 0.08971606, d: 0.11951668, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> joint_5", master: wrist_yaw, slave: joint_5, k: 0.02279915, d: 0.14561209, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> joint_6", master: shoulder_pitch, slave: joint_6, k: -0.08240358, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> joint_6", master: shoulder_pitch, slave: joint_6, k: -0.25033909, d: -0.09808213, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> joint_6", master: shoulder_pitch, slave: joint_6, k: -0.12829269, d: -0.39605210, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> joint_6", master: shoulder_yaw, slave: joint_6, k: -0.21644976, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> joint_6", master: shoulder_yaw, slave: joint_6, k: -0.16763021, d: -0.16999924, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> joint_6", master: shoulder_yaw, slave: joint_6, k: -0.26736065, d: -0.30165570, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> joint_6", master: upper_arm_roll, slave: joint_6, k: -0.12675781, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> joint_6", master: upper_arm_roll, slave: joint_6, k: -0.13307145, d: -0.11061706, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> joint_6", master: upper_arm_roll, slave: joint_6, k: -0.27697714, d: -0.22674381, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> joint_6", master: elbow_pitch, slave: joint_6, k: 0.23214326, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> joint_6", master: elbow_pitch, slave: joint_6, k: 0.55738914, d: 0.20258368, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> joint_6", master: elbow_pitch, slave: joint_6, k: -0.23778377, d: 0.68899861, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> joint_6", master: forearm_roll, slave: joint_6, k: 0.42302821, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> joint_6", master: forearm_roll, slave: joint_6, k: 0.22129480, d: 0.41837490, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> joint_6", master: forearm_roll, slave: joint_6, k: 0.02614706, d: 0.63723546, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> joint_6", master: wrist_pitch, slave: joint_6, k: -0.17638691, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> joint_6", master: wrist_pitch, slave: joint_6, k: -0.14042532, d: -0.12311806, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> joint_6", master: wrist_pitch, slave: joint_6, k: -0.01749141, d: -0.22113493, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> joint_6", master: wrist_yaw, slave: joint_6, k: -1.28288123, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> joint_6", master: wrist_yaw, slave: joint_6, k: -0.81990306, d: -0.37314739, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> joint_6", master: wrist_yaw, slave: joint_6, k: -0.72369581, d: -0.61162985, q0: 0.23273333, range: [0.23273333, 0.52360000]}
