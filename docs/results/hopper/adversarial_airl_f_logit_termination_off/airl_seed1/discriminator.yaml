# treward adversarial baseline: the network (discriminator.bin holds its parameters)
kind: airl
task: hopper
description: AIRL f(s, s') = g(s) + 0.99 h(s') - h(s), g and h MLPs 11-64-64-1, recovered reward g(s), 9986 parameters
parameters: 9986
hidden: [64, 64]
input: s (g, h) and s' (h) standardised
learner_reward: f(s, s') = g(s) + gamma h(s') - h(s) (SAC's entropy bonus stands for -log pi)
recovered_reward: g(s)
gamma: 0.99
iterations: 75
discriminator_steps: 19800
input_mean: [1.34340452, -0.009687211303, -0.4693879384, -0.04939407617, 0.1365215292, 2.389922755, -0.02040184712, -0.0006983582363, -0.1344069042, -0.02706104889, 0.1008727531]
input_scale: [0.1553318067, 0.04098279319, 0.1635015769, 0.07530304225, 0.5765529564, 0.5956471146, 1.469979923, 0.7271889614, 1.646463046, 1.684594686, 5.888193858]
