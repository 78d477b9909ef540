# CMU 141_16 wave hello, replayed at 60 fps as its motion needs (synthesized table, the lingxi5 default).
name: cmu_141_16_table
description: "CMU 141_16 wave hello, replayed at 60 fps as its motion needs (synthesized table, the lingxi5 default)."
motion: ../mocap/cmu_141_16_wave_hello.bvh
robot: lingxi5
mapping: table
rate: 100          # [Hz] control rate
motion_options: {frame_rate: 60}
