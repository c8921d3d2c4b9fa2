base: standard
sac:
  threads: 1
