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
