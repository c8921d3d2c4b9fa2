description: "standard (400k env steps), IRL seed 3, the SAC update in bf16 (sac.precision: bf16) on two threads"
base: standard
irl: {seed: 3}
sac: {threads: 2, precision: bf16}
