# CMU 13_26 direct traffic, wave: real optical motion capture, 25 s (the paper's Table 1, with the slave elbow zero).
name: cmu_13_26_table1
description: "CMU 13_26 direct traffic, wave: real optical motion capture, 25 s (the paper's Table 1, with the slave elbow zero)."
motion: ../mocap/cmu_13_26_direct_traffic_wave.bvh
robot: lingxi5
mapping: table
table: lingxi5_table1    # the paper's Table 1 (docs/mapping.md)
rate: 100          # [Hz] control rate

