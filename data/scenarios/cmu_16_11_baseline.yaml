# CMU 16_11 walk, veer left: passive arm swing, a control clip (baseline mapping).
name: cmu_16_11_baseline
description: "CMU 16_11 walk, veer left: passive arm swing, a control clip (baseline mapping)."
motion: ../mocap/cmu_16_11_walk_veer_left.bvh
robot: lingxi5
mapping: baseline
rate: 100          # [Hz] control rate

