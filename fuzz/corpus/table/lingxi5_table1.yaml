# The paper's Table 1 (Gong et al. 2018, Acta Electronica Sinica 46(2), p. 467), exactly: the
# joint-group mapping from the operator's right arm to the 5-DOF "Lingxi" slave (lingxi5).
# Eq. 1 per row: q^R_slave += k * (q^H_master - q0) + d. Angles in radians; "pi/4" etc. allowed.
# Rows of the same slave joint add up (many-to-one); a master joint may feed several slave joints
# (one-to-many) and have piecewise segments selected by its own range (range: [lo, hi]).
# Conditions: elbow_above_shoulder / elbow_below_shoulder, judged from the human model's forward
# kinematics (height of elbow_link above shoulder_link) with a hysteresis band.
#
# Known property of the published numbers: the two shoulder-roll segments are a two-piece linear
# approximation of (-sin q3, cos q3) rounded to 3 digits; they miss continuity at q3 = pi/4 by
# 2.9e-4 rad (base_yaw) and 3.8e-4 rad (shoulder_pitch). The loader warns with these sizes.
name: lingxi5_table1
master_model: human_right_arm
slave_model: lingxi5
# The rows are written in the Lingxi's joint zeros, not in lingxi5.urdf's: q^R(urdf) = rows + offset.
# Table 1's shoulder-roll rows turn the slave's UPPER ARM to where the operator's forearm points
# (up at q3 = 0: shoulder pitch d = 1 rad; left at q3 = pi/2: base yaw -1 rad), while the
# operator's elbow is bent 90 deg and mapped with k = 1. That only reproduces the hand path if
# the Lingxi's elbow angle is pi/2 when its forearm continues the upper arm, i.e. its elbow zero
# is the forearm at right angles (folded down). Our URDF's elbow zero is the straight arm, hence
# -pi/2. Measured (docs/mapping.md): wrist wrestling / lucky cat intuitive distance 0.87 -> 0.11,
# shape distance 0.19 -> 0.08. lingxi5_table1_no_offset.yaml is the same table without it.
slave_offset:
  elbow_pitch: -pi/2
condition:
  elbow_link: elbow_link
  shoulder_link: shoulder
  hysteresis: 0.02        # [m] total band of elbow height around the shoulder height
rows:
  - {motion: shoulder pitch, master: 1, slave: 2, k: 1,      d: 0,      q0: 0,     condition: elbow_above_shoulder}
  - {motion: shoulder pitch, master: 1, slave: 3, k: -2,     d: 0,      q0: 0,     condition: elbow_below_shoulder}
  - {motion: shoulder yaw,   master: 2, slave: 1, k: 1,      d: 0,      q0: 0}
  - {motion: shoulder roll,  master: 3, slave: 1, k: -0.9,   d: 0,      q0: 0,     range: [0, pi/4]}
  - {motion: shoulder roll,  master: 3, slave: 2, k: -0.374, d: 1,      q0: 0,     range: [0, pi/4]}
  - {motion: shoulder roll,  master: 3, slave: 1, k: -0.374, d: -0.707, q0: 0.785, range: [pi/4, pi/2]}
  - {motion: shoulder roll,  master: 3, slave: 2, k: -0.9,   d: 0.707,  q0: 0.785, range: [pi/4, pi/2]}
  - {motion: elbow pitch,    master: 4, slave: 3, k: 1,      d: 0,      q0: 0}
  - {motion: elbow roll,     master: 5, slave: 5, k: 1,      d: 0,      q0: 0}
  - {motion: wrist pitch,    master: 6, slave: 4, k: 2,      d: 0,      q0: 0}
  - {motion: wrist yaw,      master: 7, slave: 1, k: 0.127,  d: 0,      q0: 0}
