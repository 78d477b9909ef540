# Mapping defaults of the UR5 (docs/mapping.md, "Robot profiles").
robot: ur5
tip: tool0
table: ur5_synth
habitual: ur5_habitual
upper_arm: [upper_arm_link, forearm_link]   # shoulder lift axis -> elbow axis
forearm: [forearm_link, wrist_1_link]       # elbow axis -> wrist 1 axis
