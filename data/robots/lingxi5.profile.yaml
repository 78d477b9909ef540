# Mapping defaults of the lingxi5 slave (docs/mapping.md, "Robot profiles").
robot: lingxi5
tip: tool_link
table: lingxi5_synth            # the default table: the best by the operator-felt metrics (docs/mapping.md)
habitual: lingxi5_habitual
upper_arm: [upper_arm_link, forearm_link]   # shoulder pitch axis -> elbow axis
forearm: [forearm_link, wrist_link]         # elbow axis -> wrist pitch axis
