# Paper Fig. 8(a) on another arm: the kite mapped onto the ur5 by its synthesized table.
name: kite_ur5
description: "Paper Fig. 8(a) on the ur5: the kite through its synthesized table (data/tables/ur5_synth.yaml)."
motion: kite
robot: ur5
mapping: table
rate: 100          # [Hz] control rate
