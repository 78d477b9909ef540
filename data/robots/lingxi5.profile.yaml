# Mapping defaults of the lingxi5 slave (docs/mapping.md, "Robot profiles").
robot: lingxi5
tip: tool_link
table: lingxi5_synth            # the default table: the best by the operator-felt metrics (docs/mapping.md)
habitual: lingxi5_habitual
upper_arm: [upper_arm_link, forearm_link]   # shoulder pitch axis -> elbow axis
forearm: [forearm_link, wrist_link]         # elbow axis -> wrist pitch axis
# The gripper (docs/mapping.md, "Gripper"): one finger joint at the tool, not part of the arm
# chain; assumed dimensions like the rest of the model: each finger travels 40 mm (80 mm opening).
gripper:
  joint: gripper_finger
  type: prismatic       # [m] finger position from the centre
  closed: 0.0
  open: 0.04
  speed: 0.08           # [m/s]
  engage_time: 0.5      # [s]
