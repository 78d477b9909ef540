# CMU 141_16 wave hello, replayed at 60 fps as its motion needs (baseline mapping).
name: cmu_141_16_baseline
description: "CMU 141_16 wave hello, replayed at 60 fps as its motion needs (baseline mapping)."
motion: ../mocap/cmu_141_16_wave_hello.bvh
robot: lingxi5
mapping: baseline
rate: 100          # [Hz] control rate
motion_options: {frame_rate: 60}
