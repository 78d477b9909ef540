# Mapping defaults of the Kinova JACO2 6-DOF (docs/mapping.md, "Robot profiles").
robot: jaco2
tip: tool_link
table: jaco2_synth
habitual: jaco2_habitual
upper_arm: [link_2, link_3]   # shoulder (joint 2 axis) -> elbow (joint 3 axis)
forearm: [link_3, link_5]     # elbow -> wrist (end of the forearm, DH d4b)
