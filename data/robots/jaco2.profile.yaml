# Mapping defaults of the Kinova JACO2 6-DOF (docs/mapping.md, "Robot profiles").
robot: jaco2
tip: tool_link
table: jaco2_synth
habitual: jaco2_habitual
upper_arm: [link_2, link_3]   # shoulder (joint 2 axis) -> elbow (joint 3 axis)
forearm: [link_3, link_5]     # elbow -> wrist (end of the forearm, DH d4b)
# The gripper (docs/mapping.md, "Gripper"): the three fingers, moved together as one revolute
# joint (0 rad open, 1.2 rad closed; assumed, not from Kinova's data); not part of the DH chain.
gripper:
  joint: fingers
  type: revolute        # [rad]
  closed: 1.2
  open: 0.0
  speed: 1.0            # [rad/s]
  engage_time: 0.5      # [s]
# Weights of `teleomap synthesize jaco2` (docs/mapping.md, "Choosing the synthesis settings"): the
# target weights chosen among 0.05, 0.02, 0.01 by the held-out tool error the synthesis prints; the
# derivative weight among 0, 0.05 .. 2 by the operator-felt metrics on 300 random held-out paths.
synthesis: {posture_weight: 0.02, orientation_weight: 0.02, derivative_weight: 0.05}
