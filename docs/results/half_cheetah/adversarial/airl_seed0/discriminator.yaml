# treward adversarial baseline: the network (discriminator.bin holds its parameters)
kind: airl
task: half_cheetah
description: AIRL f(s, s') = g(s) + 0.99 h(s') - h(s), g and h MLPs 17-64-64-1, recovered reward g(s), 10754 parameters
parameters: 10754
hidden: [64, 64]
input: s (g, h) and s' (h) standardised
learner_reward: f(s, s') = g(s) + gamma h(s') - h(s) (SAC's entropy bonus stands for -log pi)
recovered_reward: g(s)
gamma: 0.99
iterations: 75
discriminator_steps: 19800
input_mean: [-0.04394828835, 0.1201241536, 0.01985373777, 0.01036532614, 0.06397355416, 0.3540741027, 0.01693085763, 0.2579924717, 5.640514351, -0.07674989676, -0.09024771223, -0.3180325848, 0.02438880043, 0.2381065048, -0.04726237955, 0.4448850627, 0.1765950376]
input_scale: [0.04966630164, 0.1413257469, 0.3903563759, 0.3645333291, 0.3788898239, 0.2418221538, 0.4865075764, 0.2232023994, 1.216544846, 0.601817842, 1.704295193, 12.30859177, 9.642789949, 11.42949019, 6.945654448, 15.54829548, 5.801447884]
