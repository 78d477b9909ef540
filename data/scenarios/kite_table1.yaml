# Paper Fig. 8(a): the hand draws a kite in a vertical plane in front of the body, free space (the paper's Table 1, with the slave elbow zero).
name: kite_table1
description: "Paper Fig. 8(a): the hand draws a kite in a vertical plane in front of the body, free space (the paper's Table 1, with the slave elbow zero)."
motion: kite
robot: lingxi5
mapping: table
table: lingxi5_table1    # the paper's Table 1 (docs/mapping.md)
rate: 100          # [Hz] control rate

