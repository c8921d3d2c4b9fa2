# the standard budget (400k env steps) with one SAC thread: two runs share the machine's two cores
base: standard
sac:
  threads: 1
