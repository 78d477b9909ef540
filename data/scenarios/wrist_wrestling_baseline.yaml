# Paper Fig. 6: upper arm forward, elbow at 90 deg, the upper-arm roll turns the forearm from up to horizontal-left (baseline mapping).
name: wrist_wrestling_baseline
description: "Paper Fig. 6: upper arm forward, elbow at 90 deg, the upper-arm roll turns the forearm from up to horizontal-left (baseline mapping)."
motion: wrist_wrestling
robot: lingxi5
mapping: baseline
rate: 100          # [Hz] control rate

