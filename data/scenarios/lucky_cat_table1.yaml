# Paper Fig. 7: upper arm swung out to the right, elbow bent, the upper-arm roll turns the forearm from up to horizontal-forward (the paper's Table 1, with the slave elbow zero).
name: lucky_cat_table1
description: "Paper Fig. 7: upper arm swung out to the right, elbow bent, the upper-arm roll turns the forearm from up to horizontal-forward (the paper's Table 1, with the slave elbow zero)."
motion: lucky_cat
robot: lingxi5
mapping: table
table: lingxi5_table1    # the paper's Table 1 (docs/mapping.md)
rate: 100          # [Hz] control rate

