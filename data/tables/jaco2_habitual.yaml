# Habitual workspace of the Kinova JACO2 6-DOF as a wheelchair-mounted arm (docs/mapping.md,
# "Robot profiles"). The operator's ranges are the shared ones. The slave's are OURS.
name: jaco2_habitual
master_model: human_right_arm
slave_model: jaco2
master: operator_habitual
slave:
  joint_1: {range: [1.43, 6.15], source: "ours: +-135 deg around 3.79 rad (217 deg), where the arm points along +x (forward of the chair); Kinova's home is 275 deg"}
  joint_2: {range: [0.82, 5.46], source: "Kinova joint limits (47-313 deg)"}
  joint_3: {range: [0.33, 5.95], source: "Kinova joint limits (19-341 deg)"}
  joint_4: {range: [0, 2*pi],    source: "ours: one turn around Kinova's home (243 deg)"}
  joint_5: {range: [0, 2*pi],    source: "ours: one turn around Kinova's home (83 deg)"}
  joint_6: {range: [0, 2*pi],    source: "ours: one turn around Kinova's home (75 deg)"}
