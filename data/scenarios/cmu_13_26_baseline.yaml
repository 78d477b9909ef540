# CMU 13_26 direct traffic, wave: real optical motion capture, 25 s (baseline mapping).
name: cmu_13_26_baseline
description: "CMU 13_26 direct traffic, wave: real optical motion capture, 25 s (baseline mapping)."
motion: ../mocap/cmu_13_26_direct_traffic_wave.bvh
robot: lingxi5
mapping: baseline
rate: 100          # [Hz] control rate

