# Mapping defaults of the UR5 (docs/mapping.md, "Robot profiles").
robot: ur5
tip: tool0
table: ur5_synth
habitual: ur5_habitual
rig: ur5                # the sensor rig sim and serve use without --rig (data/rigs/ur5.yaml: the designed rig plus end rings, docs/safety.md)
upper_arm: [upper_arm_link, forearm_link]   # shoulder lift axis -> elbow axis
forearm: [forearm_link, wrist_1_link]       # elbow axis -> wrist 1 axis
# The gripper (docs/mapping.md, "Gripper"): assumed a two-finger parallel gripper at tool0 (85 mm
# stroke, 150 mm/s, like common UR grippers); one finger joint, not part of the arm chain.
gripper:
  joint: gripper_finger
  type: prismatic       # [m] finger position from the centre
  closed: 0.0
  open: 0.0425
  speed: 0.075          # [m/s] per finger
  engage_time: 0.5      # [s]
# Target weights of `teleomap synthesize ur5` (docs/mapping.md, "Table synthesis": chosen among
# 0.05, 0.02, 0.01 by the held-out tool error the synthesis prints).
synthesis: {posture_weight: 0.01, orientation_weight: 0.01}
