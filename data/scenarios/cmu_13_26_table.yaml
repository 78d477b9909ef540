# CMU 13_26 direct traffic, wave: real optical motion capture, 25 s (synthesized table, the lingxi5 default).
name: cmu_13_26_table
description: "CMU 13_26 direct traffic, wave: real optical motion capture, 25 s (synthesized table, the lingxi5 default)."
motion: ../mocap/cmu_13_26_direct_traffic_wave.bvh
robot: lingxi5
mapping: table
rate: 100          # [Hz] control rate

