# CMU 16_11 walk, veer left: passive arm swing, a control clip (the paper's Table 1, with the slave elbow zero).
name: cmu_16_11_table1
description: "CMU 16_11 walk, veer left: passive arm swing, a control clip (the paper's Table 1, with the slave elbow zero)."
motion: ../mocap/cmu_16_11_walk_veer_left.bvh
robot: lingxi5
mapping: table
table: lingxi5_table1    # the paper's Table 1 (docs/mapping.md)
rate: 100          # [Hz] control rate

