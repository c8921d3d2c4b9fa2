description: "standard (400k env steps), IRL seed 3, fp32 on two threads (bit-identical to one thread): the fp32 reference of the bf16 seed-3 run"
base: standard
irl: {seed: 3}
sac: {threads: 2}
