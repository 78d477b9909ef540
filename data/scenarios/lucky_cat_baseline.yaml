# Paper Fig. 7: upper arm swung out to the right, elbow bent, the upper-arm roll turns the forearm from up to horizontal-forward (baseline mapping).
name: lucky_cat_baseline
description: "Paper Fig. 7: upper arm swung out to the right, elbow bent, the upper-arm roll turns the forearm from up to horizontal-forward (baseline mapping)."
motion: lucky_cat
robot: lingxi5
mapping: baseline
rate: 100          # [Hz] control rate

