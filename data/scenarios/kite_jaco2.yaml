# Paper Fig. 8(a) on another arm: the kite mapped onto the jaco2 by its synthesized table.
name: kite_jaco2
description: "Paper Fig. 8(a) on the jaco2: the kite through its synthesized table (data/tables/jaco2_synth.yaml)."
motion: kite
robot: jaco2
mapping: table
rate: 100          # [Hz] control rate
