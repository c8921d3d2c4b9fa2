# treward adversarial baseline: the network (discriminator.bin holds its parameters)
kind: airl
task: walker2d
description: AIRL f(s, s') = g(s) + 0.99 h(s') - h(s), g and h MLPs 17-64-64-1, recovered reward g(s), 10754 parameters
parameters: 10754
hidden: [64, 64]
input: s (g, h) and s' (h) standardised
learner_reward: f(s, s') = g(s) + gamma h(s') - h(s) (SAC's entropy bonus stands for -log pi)
recovered_reward: g(s)
gamma: 0.99
iterations: 75
discriminator_steps: 19800
input_mean: [1.221304329, 0.2400272071, -0.289472603, -0.2141119284, 0.1330486716, -0.4171415856, -0.4521499795, -0.4637465563, 2.809391012, -0.005098729094, -0.4105205173, -0.4324789674, -0.101906522, -0.2113214964, -1.084136, 0.07242529062, 1.216224433]
input_scale: [0.2306477515, 0.6037102129, 0.5388940526, 0.4648083609, 0.7234892462, 0.5907095201, 0.6123271186, 0.7041223635, 1.27768765, 1.183928918, 4.216258695, 4.235970516, 4.562067152, 6.189619939, 5.015652327, 5.031828555, 5.855781281]
