task: examples/robots/pogo/pogo.yaml
env_steps: 200000
updates: 195004
eval_episodes: 10
return_mean: 1757.02
return_std: 7.18997
returns: [1764.99, 1748.79, 1754.58, 1751.22, 1771.45, 1754.11, 1759.02, 1746.68, 1761.15, 1758.19]
