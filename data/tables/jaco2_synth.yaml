# Synthesised by `teleomap synthesize jaco2` (docs/mapping.md, "Table synthesis"): Eq. 1 rows
# fitted to posture-consistent targets over the operator's habitual workspace. Regenerate
# rather than edit by hand. Angles in rad.
name: jaco2_synth
master_model: human_right_arm
slave_model: jaco2
synthesis: {samples: 2500, seed: 1, segments: 3, natural: 1, scale: 1.0391, limit_margin: 0.05, tip: tool_link, habitual: jaco2_habitual}
slave_offset:
  joint_1: 2.26516350
  joint_2: 5.92756890
  joint_3: 4.87662758
  joint_4: 3.14194283
  joint_5: 1.67968089
  joint_6: 3.96746819
rows:
  - {motion: "shoulder_pitch -> joint_1", master: shoulder_pitch, slave: joint_1, k: 0.38281546, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> joint_1", master: shoulder_pitch, slave: joint_1, k: -0.00443688, d: 0.45565201, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> joint_1", master: shoulder_pitch, slave: joint_1, k: -0.35303772, d: 0.45037095, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> joint_1", master: shoulder_yaw, slave: joint_1, k: 0.56637663, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> joint_1", master: shoulder_yaw, slave: joint_1, k: 0.78526262, d: 0.44483116, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> joint_1", master: shoulder_yaw, slave: joint_1, k: 0.87356331, d: 1.06157498, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> joint_1", master: upper_arm_roll, slave: joint_1, k: -0.28362415, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> joint_1", master: upper_arm_roll, slave: joint_1, k: -0.31915066, d: -0.24750876, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> joint_1", master: upper_arm_roll, slave: joint_1, k: -0.17763503, d: -0.52602025, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> joint_1", master: elbow_pitch, slave: joint_1, k: -0.12411520, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> joint_1", master: elbow_pitch, slave: joint_1, k: -0.27197378, d: -0.10831120, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> joint_1", master: elbow_pitch, slave: joint_1, k: -0.36487257, d: -0.34565365, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> joint_1", master: forearm_roll, slave: joint_1, k: -0.07293700, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> joint_1", master: forearm_roll, slave: joint_1, k: -0.05292413, d: -0.07213469, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> joint_1", master: forearm_roll, slave: joint_1, k: -0.09584839, d: -0.12447666, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> joint_1", master: wrist_pitch, slave: joint_1, k: 0.08054977, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> joint_1", master: wrist_pitch, slave: joint_1, k: 0.03977424, d: 0.05622374, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> joint_1", master: wrist_pitch, slave: joint_1, k: 0.01579503, d: 0.08398615, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "shoulder_pitch -> joint_2", master: shoulder_pitch, slave: joint_2, k: -0.72572298, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> joint_2", master: shoulder_pitch, slave: joint_2, k: -0.82283665, d: -0.86380299, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> joint_2", master: shoulder_pitch, slave: joint_2, k: -0.19188730, d: -1.84319702, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> joint_2", master: shoulder_yaw, slave: joint_2, k: 0.12458643, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> joint_2", master: shoulder_yaw, slave: joint_2, k: -0.09996213, d: 0.09784996, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> joint_2", master: shoulder_yaw, slave: joint_2, k: -0.32651912, d: 0.01933988, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> joint_2", master: upper_arm_roll, slave: joint_2, k: -0.05755702, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> joint_2", master: upper_arm_roll, slave: joint_2, k: 0.16165958, d: -0.05022797, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> joint_2", master: upper_arm_roll, slave: joint_2, k: 0.26530148, d: 0.09084663, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> joint_2", master: elbow_pitch, slave: joint_2, k: -0.37697526, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> joint_2", master: elbow_pitch, slave: joint_2, k: -0.28024884, d: -0.32897374, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> joint_2", master: elbow_pitch, slave: joint_2, k: -0.11310180, d: -0.57353756, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> joint_2", master: forearm_roll, slave: joint_2, k: 0.03079084, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> joint_2", master: forearm_roll, slave: joint_2, k: 0.01936921, d: 0.03045214, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> joint_2", master: forearm_roll, slave: joint_2, k: -0.03375855, d: 0.04960829, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> joint_2", master: wrist_pitch, slave: joint_2, k: -0.09464926, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> joint_2", master: wrist_pitch, slave: joint_2, k: -0.07890255, d: -0.06606518, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> joint_2", master: wrist_pitch, slave: joint_2, k: -0.05064826, d: -0.12113916, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> joint_2", master: wrist_yaw, slave: joint_2, k: 0.11692885, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> joint_2", master: wrist_yaw, slave: joint_2, k: 0.10040636, d: 0.03401071, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> joint_2", master: wrist_yaw, slave: joint_2, k: 0.09898011, d: 0.06321557, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> joint_3", master: shoulder_pitch, slave: joint_3, k: -0.60002140, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> joint_3", master: shoulder_pitch, slave: joint_3, k: -0.62484597, d: -0.71418473, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> joint_3", master: shoulder_pitch, slave: joint_3, k: 0.02169895, d: -1.45791730, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> joint_3", master: shoulder_yaw, slave: joint_3, k: 0.44875508, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> joint_3", master: shoulder_yaw, slave: joint_3, k: 0.24534397, d: 0.35245142, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> joint_3", master: shoulder_yaw, slave: joint_3, k: -0.26931252, d: 0.54514412, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> joint_3", master: upper_arm_roll, slave: joint_3, k: -0.23774933, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> joint_3", master: upper_arm_roll, slave: joint_3, k: -0.04716520, d: -0.20747543, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> joint_3", master: upper_arm_roll, slave: joint_3, k: 0.00048812, d: -0.24863483, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> joint_3", master: elbow_pitch, slave: joint_3, k: -0.18442844, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> joint_3", master: elbow_pitch, slave: joint_3, k: -0.06727539, d: -0.16094455, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> joint_3", master: elbow_pitch, slave: joint_3, k: 0.00678231, d: -0.21965354, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> joint_3", master: forearm_roll, slave: joint_3, k: -0.01438768, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> joint_3", master: forearm_roll, slave: joint_3, k: 0.01333726, d: -0.01422941, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> joint_3", master: forearm_roll, slave: joint_3, k: -0.03217775, d: -0.00103886, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> joint_3", master: wrist_pitch, slave: joint_3, k: -0.13970326, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> joint_3", master: wrist_pitch, slave: joint_3, k: -0.13312863, d: -0.09751288, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> joint_3", master: wrist_pitch, slave: joint_3, k: -0.06316159, d: -0.19043666, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> joint_3", master: wrist_yaw, slave: joint_3, k: 0.15048490, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> joint_3", master: wrist_yaw, slave: joint_3, k: 0.10745196, d: 0.04377104, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> joint_3", master: wrist_yaw, slave: joint_3, k: 0.07697962, d: 0.07502524, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> joint_4", master: shoulder_pitch, slave: joint_4, k: -0.09990069, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> joint_4", master: shoulder_pitch, slave: joint_4, k: 0.36951530, d: -0.11890833, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> joint_4", master: shoulder_pitch, slave: joint_4, k: 0.01180085, d: 0.32091296, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> joint_4", master: shoulder_yaw, slave: joint_4, k: -0.16003999, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> joint_4", master: shoulder_yaw, slave: joint_4, k: -0.09425138, d: -0.12569512, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> joint_4", master: shoulder_yaw, slave: joint_4, k: -0.43721534, d: -0.19971998, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> joint_4", master: upper_arm_roll, slave: joint_4, k: 0.37166749, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> joint_4", master: upper_arm_roll, slave: joint_4, k: 0.19167091, d: 0.32434107, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> joint_4", master: upper_arm_roll, slave: joint_4, k: 0.06579436, d: 0.49160550, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> joint_4", master: elbow_pitch, slave: joint_4, k: 0.20556249, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> joint_4", master: elbow_pitch, slave: joint_4, k: 0.26785074, d: 0.17938754, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> joint_4", master: elbow_pitch, slave: joint_4, k: 0.23604457, d: 0.41313194, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> joint_4", master: forearm_roll, slave: joint_4, k: -0.35272261, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> joint_4", master: forearm_roll, slave: joint_4, k: -0.22299420, d: -0.34884266, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> joint_4", master: forearm_roll, slave: joint_4, k: -0.34907586, d: -0.56938393, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> joint_4", master: wrist_pitch, slave: joint_4, k: -0.54661073, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> joint_4", master: wrist_pitch, slave: joint_4, k: -0.25748208, d: -0.38153429, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> joint_4", master: wrist_pitch, slave: joint_4, k: -0.32903741, d: -0.56125678, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> joint_4", master: wrist_yaw, slave: joint_4, k: -0.21480663, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> joint_4", master: wrist_yaw, slave: joint_4, k: -0.34374535, d: -0.06248009, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> joint_4", master: wrist_yaw, slave: joint_4, k: -0.28360374, d: -0.16246415, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> joint_5", master: shoulder_pitch, slave: joint_5, k: -0.54608132, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> joint_5", master: shoulder_pitch, slave: joint_5, k: -0.45461839, d: -0.64998172, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> joint_5", master: shoulder_pitch, slave: joint_5, k: 0.63653928, d: -1.19109827, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> joint_5", master: shoulder_yaw, slave: joint_5, k: 0.20536437, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> joint_5", master: shoulder_yaw, slave: joint_5, k: 0.12826307, d: 0.16129280, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> joint_5", master: shoulder_yaw, slave: joint_5, k: 0.28017740, d: 0.26203038, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> joint_5", master: upper_arm_roll, slave: joint_5, k: -0.23007223, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> joint_5", master: upper_arm_roll, slave: joint_5, k: -0.03438004, d: -0.20077589, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> joint_5", master: upper_arm_roll, slave: joint_5, k: 0.23937777, d: -0.23077814, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> joint_5", master: elbow_pitch, slave: joint_5, k: -0.29521213, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> joint_5", master: elbow_pitch, slave: joint_5, k: -0.01528722, d: -0.25762178, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> joint_5", master: elbow_pitch, slave: joint_5, k: 0.64123847, d: -0.27096243, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> joint_5", master: forearm_roll, slave: joint_5, k: -0.00829695, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> joint_5", master: forearm_roll, slave: joint_5, k: 0.03949428, d: -0.00820568, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> joint_5", master: forearm_roll, slave: joint_5, k: 0.02622150, d: 0.03085416, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> joint_5", master: wrist_pitch, slave: joint_5, k: 0.11852919, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> joint_5", master: wrist_pitch, slave: joint_5, k: 0.38117143, d: 0.08273338, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> joint_5", master: wrist_pitch, slave: joint_5, k: 0.47984178, d: 0.34879103, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> joint_5", master: wrist_yaw, slave: joint_5, k: -0.19877358, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> joint_5", master: wrist_yaw, slave: joint_5, k: -0.15072464, d: -0.05781661, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> joint_5", master: wrist_yaw, slave: joint_5, k: 0.03474452, d: -0.10165738, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> joint_6", master: shoulder_pitch, slave: joint_6, k: -0.63588298, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> joint_6", master: shoulder_pitch, slave: joint_6, k: -0.42930163, d: -0.75686954, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> joint_6", master: shoulder_pitch, slave: joint_6, k: -1.01488826, d: -1.26785243, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> joint_6", master: shoulder_yaw, slave: joint_6, k: 0.35266716, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> joint_6", master: shoulder_yaw, slave: joint_6, k: 0.08567308, d: 0.27698414, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> joint_6", master: shoulder_yaw, slave: joint_6, k: -0.24168355, d: 0.34427162, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> joint_6", master: upper_arm_roll, slave: joint_6, k: -0.08151806, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> joint_6", master: upper_arm_roll, slave: joint_6, k: -0.00021566, d: -0.07113793, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> joint_6", master: upper_arm_roll, slave: joint_6, k: -0.05733927, d: -0.07132612, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> joint_6", master: elbow_pitch, slave: joint_6, k: -0.31761738, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> joint_6", master: elbow_pitch, slave: joint_6, k: -0.60676107, d: -0.27717410, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> joint_6", master: elbow_pitch, slave: joint_6, k: -0.59086740, d: -0.80667425, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> joint_6", master: forearm_roll, slave: joint_6, k: -0.04077735, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> joint_6", master: forearm_roll, slave: joint_6, k: -0.20345530, d: -0.04032880, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> joint_6", master: forearm_roll, slave: joint_6, k: -0.19596300, d: -0.24154609, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> joint_6", master: wrist_pitch, slave: joint_6, k: 0.18676726, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> joint_6", master: wrist_pitch, slave: joint_6, k: 0.14681448, d: 0.13036355, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> joint_6", master: wrist_pitch, slave: joint_6, k: 0.18159314, d: 0.23284006, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> joint_6", master: wrist_yaw, slave: joint_6, k: 0.32001175, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> joint_6", master: wrist_yaw, slave: joint_6, k: 0.79317200, d: 0.09308075, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> joint_6", master: wrist_yaw, slave: joint_6, k: 0.75028720, d: 0.32378804, q0: 0.23273333, range: [0.23273333, 0.52360000]}
