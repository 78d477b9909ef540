# Paper Fig. 6: upper arm forward, elbow at 90 deg, the upper-arm roll turns the forearm from up to horizontal-left (the paper's Table 1, with the slave elbow zero).
name: wrist_wrestling_table1
description: "Paper Fig. 6: upper arm forward, elbow at 90 deg, the upper-arm roll turns the forearm from up to horizontal-left (the paper's Table 1, with the slave elbow zero)."
motion: wrist_wrestling
robot: lingxi5
mapping: table
table: lingxi5_table1    # the paper's Table 1 (docs/mapping.md)
rate: 100          # [Hz] control rate

