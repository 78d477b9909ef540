# Paper Fig. 6: upper arm forward, elbow at 90 deg, the upper-arm roll turns the forearm from up to horizontal-left (synthesized table, the lingxi5 default).
name: wrist_wrestling_table
description: "Paper Fig. 6: upper arm forward, elbow at 90 deg, the upper-arm roll turns the forearm from up to horizontal-left (synthesized table, the lingxi5 default)."
motion: wrist_wrestling
robot: lingxi5
mapping: table
rate: 100          # [Hz] control rate

