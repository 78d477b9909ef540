# Paper Fig. 8(a): the hand draws a kite in a vertical plane in front of the body, free space (baseline mapping).
name: kite_baseline
description: "Paper Fig. 8(a): the hand draws a kite in a vertical plane in front of the body, free space (baseline mapping)."
motion: kite
robot: lingxi5
mapping: baseline
rate: 100          # [Hz] control rate

