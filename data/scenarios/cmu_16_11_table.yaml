# CMU 16_11 walk, veer left: passive arm swing, a control clip (synthesized table, the lingxi5 default).
name: cmu_16_11_table
description: "CMU 16_11 walk, veer left: passive arm swing, a control clip (synthesized table, the lingxi5 default)."
motion: ../mocap/cmu_16_11_walk_veer_left.bvh
robot: lingxi5
mapping: table
rate: 100          # [Hz] control rate

