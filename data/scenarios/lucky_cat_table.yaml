# Paper Fig. 7: upper arm swung out to the right, elbow bent, the upper-arm roll turns the forearm from up to horizontal-forward (synthesized table, the lingxi5 default).
name: lucky_cat_table
description: "Paper Fig. 7: upper arm swung out to the right, elbow bent, the upper-arm roll turns the forearm from up to horizontal-forward (synthesized table, the lingxi5 default)."
motion: lucky_cat
robot: lingxi5
mapping: table
rate: 100          # [Hz] control rate

