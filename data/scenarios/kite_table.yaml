# Paper Fig. 8(a): the hand draws a kite in a vertical plane in front of the body, free space (synthesized table, the lingxi5 default).
name: kite_table
description: "Paper Fig. 8(a): the hand draws a kite in a vertical plane in front of the body, free space (synthesized table, the lingxi5 default)."
motion: kite
robot: lingxi5
mapping: table
rate: 100          # [Hz] control rate

