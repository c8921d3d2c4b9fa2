task: examples/robots/strider/strider.yaml  # trained from a copy of this file, robot: section identical
env_steps: 200000
updates: 195004
eval_episodes: 10
return_mean: 1738.14
return_std: 34.0168
returns: [1745.88, 1754.04, 1770.49, 1752.41, 1730.68, 1646.46, 1727.24, 1761.59, 1727.01, 1765.61]
