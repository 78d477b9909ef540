# Synthesised by `teleomap synthesize jaco2` (docs/mapping.md, "Table synthesis"): Eq. 1 rows
# fitted to posture-consistent targets over the operator's habitual workspace. Regenerate
# rather than edit by hand. Angles in rad.
name: jaco2_synth
master_model: human_right_arm
slave_model: jaco2
synthesis: {samples: 2500, seed: 1, segments: 3, scale: 1.0391, limit_margin: 0.05, tip: tool_link, habitual: "/work/main/data/tables/jaco2_habitual.yaml"}
slave_offset:
  joint_1: 2.02982909
  joint_2: 5.64881590
  joint_3: 4.84654203
  joint_4: 2.98675884
  joint_5: 0.90666337
  joint_6: 3.33331678
rows:
  - {motion: "shoulder_pitch -> joint_1", master: shoulder_pitch, slave: joint_1, k: 0.35728055, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> joint_1", master: shoulder_pitch, slave: joint_1, k: 0.00293221, d: 0.42525870, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> joint_1", master: shoulder_pitch, slave: joint_1, k: -0.20973133, d: 0.42874880, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> joint_1", master: shoulder_yaw, slave: joint_1, k: 0.43951835, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> joint_1", master: shoulder_yaw, slave: joint_1, k: 0.73330102, d: 0.34519690, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> joint_1", master: shoulder_yaw, slave: joint_1, k: 0.92891398, d: 0.92113017, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> joint_1", master: upper_arm_roll, slave: joint_1, k: -0.12386359, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> joint_1", master: upper_arm_roll, slave: joint_1, k: -0.15541636, d: -0.10809137, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> joint_1", master: upper_arm_roll, slave: joint_1, k: 0.01817734, d: -0.24371773, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> joint_1", master: elbow_pitch, slave: joint_1, k: -0.05511568, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> joint_1", master: elbow_pitch, slave: joint_1, k: -0.18682224, d: -0.04809762, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> joint_1", master: elbow_pitch, slave: joint_1, k: -0.13532515, d: -0.21113116, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> joint_1", master: forearm_roll, slave: joint_1, k: -0.03570486, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> joint_1", master: forearm_roll, slave: joint_1, k: -0.05154219, d: -0.03531210, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> joint_1", master: forearm_roll, slave: joint_1, k: -0.06143183, d: -0.08628733, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_yaw -> joint_1", master: wrist_yaw, slave: joint_1, k: 0.00940914, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> joint_1", master: wrist_yaw, slave: joint_1, k: 0.06242864, d: 0.00273681, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> joint_1", master: wrist_yaw, slave: joint_1, k: 0.03542914, d: 0.02089521, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> joint_2", master: shoulder_pitch, slave: joint_2, k: -0.59524158, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> joint_2", master: shoulder_pitch, slave: joint_2, k: -0.61184217, d: -0.70849549, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> joint_2", master: shoulder_pitch, slave: joint_2, k: -0.09347338, d: -1.43675007, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> joint_2", master: shoulder_yaw, slave: joint_2, k: 0.13928109, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> joint_2", master: shoulder_yaw, slave: joint_2, k: -0.11265581, d: 0.10939111, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> joint_2", master: shoulder_yaw, slave: joint_2, k: -0.58888863, d: 0.02091144, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> joint_2", master: upper_arm_roll, slave: joint_2, k: 0.00019693, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> joint_2", master: upper_arm_roll, slave: joint_2, k: 0.08899724, d: 0.00017186, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> joint_2", master: upper_arm_roll, slave: joint_2, k: 0.29641817, d: 0.07783660, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> joint_2", master: elbow_pitch, slave: joint_2, k: -0.26623452, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> joint_2", master: elbow_pitch, slave: joint_2, k: -0.26622782, d: -0.23233400, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> joint_2", master: elbow_pitch, slave: joint_2, k: -0.26591575, d: -0.46466214, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "wrist_pitch -> joint_2", master: wrist_pitch, slave: joint_2, k: -0.08568934, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> joint_2", master: wrist_pitch, slave: joint_2, k: -0.19437990, d: -0.05981116, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> joint_2", master: wrist_pitch, slave: joint_2, k: -0.03042118, d: -0.19548833, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> joint_2", master: wrist_yaw, slave: joint_2, k: 0.14528012, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> joint_2", master: wrist_yaw, slave: joint_2, k: 0.08610993, d: 0.04225715, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> joint_2", master: wrist_yaw, slave: joint_2, k: 0.04705928, d: 0.06730365, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> joint_3", master: shoulder_pitch, slave: joint_3, k: -0.57892142, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> joint_3", master: shoulder_pitch, slave: joint_3, k: -0.43819647, d: -0.68907016, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> joint_3", master: shoulder_pitch, slave: joint_3, k: 0.06318842, d: -1.21064027, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> joint_3", master: shoulder_yaw, slave: joint_3, k: 0.51465308, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> joint_3", master: shoulder_yaw, slave: joint_3, k: 0.22473385, d: 0.40420759, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> joint_3", master: shoulder_yaw, slave: joint_3, k: -0.50205530, d: 0.58071314, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> joint_3", master: upper_arm_roll, slave: joint_3, k: -0.16458597, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> joint_3", master: upper_arm_roll, slave: joint_3, k: -0.04716317, d: -0.14362835, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> joint_3", master: upper_arm_roll, slave: joint_3, k: 0.30850542, d: -0.18478598, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> joint_3", master: elbow_pitch, slave: joint_3, k: -0.12374669, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> joint_3", master: elbow_pitch, slave: joint_3, k: -0.17449668, d: -0.10798961, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> joint_3", master: elbow_pitch, slave: joint_3, k: -0.17240391, d: -0.26026704, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> joint_3", master: forearm_roll, slave: joint_3, k: 0.00762319, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> joint_3", master: forearm_roll, slave: joint_3, k: -0.04895766, d: 0.00753933, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> joint_3", master: forearm_roll, slave: joint_3, k: -0.05222020, d: -0.04087979, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> joint_3", master: wrist_pitch, slave: joint_3, k: -0.13766087, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> joint_3", master: wrist_pitch, slave: joint_3, k: -0.35824190, d: -0.09608729, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> joint_3", master: wrist_pitch, slave: joint_3, k: -0.03270233, d: -0.34614013, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> joint_3", master: wrist_yaw, slave: joint_3, k: 0.23581207, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> joint_3", master: wrist_yaw, slave: joint_3, k: 0.06393473, d: 0.06858987, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> joint_3", master: wrist_yaw, slave: joint_3, k: 0.13017649, d: 0.08718635, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> joint_4", master: shoulder_pitch, slave: joint_4, k: -0.00020711, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> joint_4", master: shoulder_pitch, slave: joint_4, k: 0.12574077, d: -0.00024652, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> joint_4", master: shoulder_pitch, slave: joint_4, k: 0.14952078, d: 0.14941837, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> joint_4", master: shoulder_yaw, slave: joint_4, k: -0.19595813, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> joint_4", master: shoulder_yaw, slave: joint_4, k: -0.08677905, d: -0.15390515, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> joint_4", master: shoulder_yaw, slave: joint_4, k: -0.57210804, d: -0.22206125, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> joint_4", master: upper_arm_roll, slave: joint_4, k: 0.45073818, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> joint_4", master: upper_arm_roll, slave: joint_4, k: 0.16251137, d: 0.39334326, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> joint_4", master: upper_arm_roll, slave: joint_4, k: 0.28102291, d: 0.53516119, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> joint_4", master: elbow_pitch, slave: joint_4, k: 0.15359313, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> joint_4", master: elbow_pitch, slave: joint_4, k: 0.14652029, d: 0.13403561, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> joint_4", master: elbow_pitch, slave: joint_4, k: 0.15526053, d: 0.26189897, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> joint_4", master: forearm_roll, slave: joint_4, k: -0.29795395, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> joint_4", master: forearm_roll, slave: joint_4, k: -0.25610834, d: -0.29467646, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> joint_4", master: forearm_roll, slave: joint_4, k: -0.30172589, d: -0.54796760, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> joint_4", master: wrist_pitch, slave: joint_4, k: -0.21145408, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> joint_4", master: wrist_pitch, slave: joint_4, k: -0.31091276, d: -0.14759495, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> joint_4", master: wrist_pitch, slave: joint_4, k: -0.28206221, d: -0.36461205, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> joint_4", master: wrist_yaw, slave: joint_4, k: -0.28630634, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> joint_4", master: wrist_yaw, slave: joint_4, k: -0.14880278, d: -0.08327697, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> joint_4", master: wrist_yaw, slave: joint_4, k: -0.36473107, d: -0.12655874, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> joint_5", master: shoulder_pitch, slave: joint_5, k: -0.33923106, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> joint_5", master: shoulder_pitch, slave: joint_5, k: -0.31653652, d: -0.40377500, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> joint_5", master: shoulder_pitch, slave: joint_5, k: 0.58064186, d: -0.78053749, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> joint_5", master: shoulder_yaw, slave: joint_5, k: 0.30546031, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> joint_5", master: shoulder_yaw, slave: joint_5, k: 0.02030391, d: 0.23990796, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> joint_5", master: shoulder_yaw, slave: joint_5, k: -0.15431146, d: 0.25585462, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> joint_5", master: upper_arm_roll, slave: joint_5, k: -0.16220624, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> joint_5", master: upper_arm_roll, slave: joint_5, k: -0.01849702, d: -0.14155165, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> joint_5", master: upper_arm_roll, slave: joint_5, k: 0.37990872, d: -0.15769334, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> joint_5", master: elbow_pitch, slave: joint_5, k: -0.03306066, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> joint_5", master: elbow_pitch, slave: joint_5, k: 0.19252630, d: -0.02885094, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> joint_5", master: elbow_pitch, slave: joint_5, k: 0.36207514, d: 0.13916035, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> joint_5", master: forearm_roll, slave: joint_5, k: -0.02306357, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> joint_5", master: forearm_roll, slave: joint_5, k: 0.03766713, d: -0.02280987, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> joint_5", master: forearm_roll, slave: joint_5, k: 0.17892234, d: 0.01444293, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> joint_5", master: wrist_pitch, slave: joint_5, k: 0.19075421, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> joint_5", master: wrist_pitch, slave: joint_5, k: 0.37663943, d: 0.13314644, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> joint_5", master: wrist_pitch, slave: joint_5, k: 0.35236099, d: 0.39604076, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> joint_5", master: wrist_yaw, slave: joint_5, k: 0.04788928, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> joint_5", master: wrist_yaw, slave: joint_5, k: 0.07340861, d: 0.01392939, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> joint_5", master: wrist_yaw, slave: joint_5, k: -0.28657202, d: 0.03528151, q0: 0.23273333, range: [0.23273333, 0.52360000]}
  - {motion: "shoulder_pitch -> joint_6", master: shoulder_pitch, slave: joint_6, k: -0.53240053, d: 0.00000000, q0: -2.00000000, range: [-2.00000000, -0.80973456]}
  - {motion: "shoulder_pitch -> joint_6", master: shoulder_pitch, slave: joint_6, k: -0.10124607, d: -0.63369795, q0: -0.80973456, range: [-0.80973456, 0.38053088]}
  - {motion: "shoulder_pitch -> joint_6", master: shoulder_pitch, slave: joint_6, k: -0.16280324, d: -0.75420765, q0: 0.38053088, range: [0.38053088, 1.57079633]}
  - {motion: "shoulder_yaw -> joint_6", master: shoulder_yaw, slave: joint_6, k: 0.35876548, d: 0.00000000, q0: -0.78539816, range: [-0.78539816, 0.00000000]}
  - {motion: "shoulder_yaw -> joint_6", master: shoulder_yaw, slave: joint_6, k: 0.13075286, d: 0.28177375, q0: 0.00000000, range: [0.00000000, 0.78539816]}
  - {motion: "shoulder_yaw -> joint_6", master: shoulder_yaw, slave: joint_6, k: -0.43649170, d: 0.38446680, q0: 0.78539816, range: [0.78539816, 1.57079633]}
  - {motion: "upper_arm_roll -> joint_6", master: upper_arm_roll, slave: joint_6, k: 0.10490872, d: 0.00000000, q0: -1.04719755, range: [-1.04719755, -0.17453293]}
  - {motion: "upper_arm_roll -> joint_6", master: upper_arm_roll, slave: joint_6, k: -0.32182762, d: 0.09155013, q0: -0.17453293, range: [-0.17453293, 0.69813170]}
  - {motion: "upper_arm_roll -> joint_6", master: upper_arm_roll, slave: joint_6, k: -0.24013326, d: -0.18929746, q0: 0.69813170, range: [0.69813170, 1.57079633]}
  - {motion: "elbow_pitch -> joint_6", master: elbow_pitch, slave: joint_6, k: -0.41292439, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.87266667]}
  - {motion: "elbow_pitch -> joint_6", master: elbow_pitch, slave: joint_6, k: -0.45894697, d: -0.36034535, q0: 0.87266667, range: [0.87266667, 1.74533333]}
  - {motion: "elbow_pitch -> joint_6", master: elbow_pitch, slave: joint_6, k: -0.67485136, d: -0.76085307, q0: 1.74533333, range: [1.74533333, 2.61800000]}
  - {motion: "forearm_roll -> joint_6", master: forearm_roll, slave: joint_6, k: -0.05603000, d: 0.00000000, q0: 0.00000000, range: [0.00000000, 0.98900000]}
  - {motion: "forearm_roll -> joint_6", master: forearm_roll, slave: joint_6, k: 0.32473275, d: -0.05541367, q0: 0.98900000, range: [0.98900000, 1.97800000]}
  - {motion: "forearm_roll -> joint_6", master: forearm_roll, slave: joint_6, k: -0.25939389, d: 0.26574702, q0: 1.97800000, range: [1.97800000, 2.96700000]}
  - {motion: "wrist_pitch -> joint_6", master: wrist_pitch, slave: joint_6, k: 0.11020429, d: 0.00000000, q0: -1.04700000, range: [-1.04700000, -0.34900000]}
  - {motion: "wrist_pitch -> joint_6", master: wrist_pitch, slave: joint_6, k: 0.19090296, d: 0.07692260, q0: -0.34900000, range: [-0.34900000, 0.34900000]}
  - {motion: "wrist_pitch -> joint_6", master: wrist_pitch, slave: joint_6, k: 0.43579210, d: 0.21017286, q0: 0.34900000, range: [0.34900000, 1.04700000]}
  - {motion: "wrist_yaw -> joint_6", master: wrist_yaw, slave: joint_6, k: 0.77309937, d: 0.00000000, q0: -0.34900000, range: [-0.34900000, -0.05813333]}
  - {motion: "wrist_yaw -> joint_6", master: wrist_yaw, slave: joint_6, k: 0.66945198, d: 0.22486884, q0: -0.05813333, range: [-0.05813333, 0.23273333]}
  - {motion: "wrist_yaw -> joint_6", master: wrist_yaw, slave: joint_6, k: 0.65401212, d: 0.41959010, q0: 0.23273333, range: [0.23273333, 0.52360000]}
