# Paper Fig. 7: upper arm swung out to the right, elbow bent, the upper-arm roll turns the forearm from up to horizontal-forward (table mapping).
name: lucky_cat_table
description: "Paper Fig. 7: upper arm swung out to the right, elbow bent, the upper-arm roll turns the forearm from up to horizontal-forward (table mapping)."
motion: lucky_cat
robot: lingxi5
mapping: table
rate: 100          # [Hz] control rate

