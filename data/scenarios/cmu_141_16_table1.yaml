# CMU 141_16 wave hello, replayed at 60 fps as its motion needs (the paper's Table 1, with the slave elbow zero).
name: cmu_141_16_table1
description: "CMU 141_16 wave hello, replayed at 60 fps as its motion needs (the paper's Table 1, with the slave elbow zero)."
motion: ../mocap/cmu_141_16_wave_hello.bvh
robot: lingxi5
mapping: table
table: lingxi5_table1    # the paper's Table 1 (docs/mapping.md)
rate: 100          # [Hz] control rate
motion_options: {frame_rate: 60}
