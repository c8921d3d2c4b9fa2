# treward evaluate --reward runs/results_half_cheetah_standard/irl_proposed/reward.yaml --policy runs/results_half_cheetah_standard/irl_proposed/policy.bin --bag data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: 61.72*rootx_vel - 1.915*rooty_vel + 1.025*ffoot_vel - 27.33*rootx_vel*rooty_vel - 52.46*rootx_vel*ffoot_vel - 37.91*rooty_vel*ffoot_vel - 74.71*rootx_vel*rooty_vel*ffoot_vel - 7.284*ffoot + 15.14*ffoot*rootx_vel + 53.35*rootx_vel^2 - 0.6045*ffoot*rootx_vel^2 + 156.8*rootx_vel^3
reward_parameters: 12
config:
  episodes: 10
  seeds: 3
  seed_base: 3000000
  correlation_trajectories: 150
  wasserstein_states: 1000
  wasserstein_seed: 0
  max_episode_steps: 1000
  terminate_when_unhealthy: true
  actions: deterministic
learner:
  policy_file: runs/results_half_cheetah_standard/irl_proposed/policy.bin
  pooled:
    episodes: 30
    return_mean: 5679.230865
    return_std: 62.32178224
    mean_x_velocity: 6.098901343
    mean_length: 1000
  std_of_seed_means: 26.97652528
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5697.956431
        return_std: 64.57555101
        mean_x_velocity: 6.117907147
        mean_length: 1000
        returns: [5607.067333, 5721.54906, 5747.661184, 5689.325104, 5729.654624, 5787.764275, 5640.46172, 5782.782152, 5596.343417, 5676.955435]
        x_velocities: [6.025065826, 6.139430231, 6.16618565, 6.109406668, 6.148179254, 6.212355458, 6.062321394, 6.205544937, 6.015456055, 6.095125998]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5698.653743
        return_std: 52.5047397
        mean_x_velocity: 6.118757375
        mean_length: 1000
        returns: [5680.563494, 5773.19843, 5638.612921, 5695.81019, 5686.840412, 5670.077475, 5732.272244, 5806.084771, 5650.336662, 5652.740829]
        x_velocities: [6.099856669, 6.193420553, 6.060210985, 6.113933678, 6.107520345, 6.090770975, 6.154184845, 6.221084117, 6.072284164, 6.074307418]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5641.082421
        return_std: 50.41889922
        mean_x_velocity: 6.060039508
        mean_length: 1000
        returns: [5648.802512, 5620.330858, 5543.904722, 5605.069555, 5732.079111, 5619.008164, 5643.412059, 5712.18665, 5629.71841, 5656.312171]
        x_velocities: [6.067947099, 6.035579312, 5.965060631, 6.023024847, 6.153097529, 6.038851619, 6.057524793, 6.132368503, 6.052212506, 6.074728241]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/half_cheetah_expert.bin
  pooled:
    episodes: 30
    return_mean: 5638.136675
    return_std: 62.09803982
    mean_x_velocity: 6.056317088
    mean_length: 1000
  std_of_seed_means: 29.96361454
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5651.374388
        return_std: 56.24494592
        mean_x_velocity: 6.069762902
        mean_length: 1000
        returns: [5676.593811, 5643.318807, 5496.999396, 5622.574324, 5657.449815, 5700.364115, 5682.694881, 5687.123737, 5655.784072, 5690.840922]
        x_velocities: [6.095223524, 6.061172098, 5.914002176, 6.039285093, 6.080414131, 6.116858028, 6.101440383, 6.105378677, 6.074576736, 6.109278173]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5596.656673
        return_std: 41.47044008
        mean_x_velocity: 6.014246604
        mean_length: 1000
        returns: [5576.627735, 5612.168546, 5536.456805, 5562.307594, 5640.456278, 5586.047166, 5612.113418, 5664.252791, 5539.253869, 5636.882523]
        x_velocities: [5.990944153, 6.029763131, 5.954547227, 5.978321094, 6.062438574, 6.004288572, 6.028139615, 6.082491136, 5.959299591, 6.052232947]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5666.378965
        return_std: 63.18032699
        mean_x_velocity: 6.084941756
        mean_length: 1000
        returns: [5664.658684, 5593.942654, 5787.609218, 5549.674952, 5664.470317, 5666.862458, 5693.29053, 5699.941627, 5718.788679, 5624.550528]
        x_velocities: [6.085056786, 6.012900454, 6.206409823, 5.967540482, 6.08554525, 6.083151343, 6.110857548, 6.119938661, 6.13742603, 6.040591188]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 100
  return_mean: 5260.170677
  return_std: 68.52549585
expert_reference: expert_demos
expert_return: 5260.170677
return_ratio: 1.079666652
correlation:
  pearson: 0.9987597594
  pearson_without_learner: 0.9995767219
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 49400.42752, 1000]
    - [expert_policy_rollouts, 5516.444315, 46610.80252, 1000]
    - [expert_policy_rollouts, 5705.221824, 51901.99516, 1000]
    - [expert_policy_rollouts, 5535.580375, 47065.24612, 1000]
    - [expert_policy_rollouts, 5693.466849, 51192.72422, 1000]
    - [expert_policy_rollouts, 5525.734575, 46884.64293, 1000]
    - [expert_policy_rollouts, 5495.14379, 46561.21782, 1000]
    - [expert_policy_rollouts, 5663.237617, 50900.4663, 1000]
    - [expert_policy_rollouts, 5574.007402, 48191.48424, 1000]
    - [expert_policy_rollouts, 5575.568602, 48164.91472, 1000]
    - [expert_policy_rollouts, 5382.354018, 43125.22981, 1000]
    - [expert_policy_rollouts, 5637.947771, 49906.80487, 1000]
    - [expert_policy_rollouts, 5633.585168, 49660.31164, 1000]
    - [expert_policy_rollouts, 5714.946025, 51593.1307, 1000]
    - [expert_policy_rollouts, 5591.384995, 48842.34248, 1000]
    - [expert_policy_rollouts, 5620.163879, 49155.12294, 1000]
    - [expert_policy_rollouts, 5685.453349, 51241.51611, 1000]
    - [expert_policy_rollouts, 5700.89128, 51480.31476, 1000]
    - [expert_policy_rollouts, 5620.805973, 49466.82069, 1000]
    - [expert_policy_rollouts, 5675.758826, 51111.38318, 1000]
    - [expert_policy_rollouts, 5658.891706, 50387.88185, 1000]
    - [expert_policy_rollouts, 5682.468694, 50859.10221, 1000]
    - [expert_policy_rollouts, 5630.423941, 49830.06495, 1000]
    - [expert_policy_rollouts, 5615.643035, 49361.90832, 1000]
    - [expert_policy_rollouts, 5527.276105, 47238.60923, 1000]
    - [expert_policy_rollouts, 5542.543462, 47479.7688, 1000]
    - [expert_policy_rollouts, 5606.505707, 48899.77836, 1000]
    - [expert_policy_rollouts, 5593.955701, 48749.34559, 1000]
    - [expert_policy_rollouts, 5660.693622, 50394.5199, 1000]
    - [expert_policy_rollouts, 5607.383154, 49293.88625, 1000]
    - [expert_policy_rollouts, 5701.912259, 51263.16879, 1000]
    - [expert_policy_rollouts, 5587.315214, 48765.73106, 1000]
    - [expert_policy_rollouts, 5580.017276, 48246.45484, 1000]
    - [expert_policy_rollouts, 5577.410829, 48066.46564, 1000]
    - [expert_policy_rollouts, 5658.118261, 50323.63423, 1000]
    - [expert_policy_rollouts, 5626.344991, 49528.86765, 1000]
    - [expert_policy_rollouts, 5572.835391, 48323.95274, 1000]
    - [expert_policy_rollouts, 5649.156632, 50093.77371, 1000]
    - [expert_policy_rollouts, 5675.92379, 51099.11266, 1000]
    - [expert_policy_rollouts, 5651.796395, 50396.51639, 1000]
    - [expert_policy_rollouts, 5651.299773, 50341.29338, 1000]
    - [expert_policy_rollouts, 5563.935557, 47849.06612, 1000]
    - [expert_policy_rollouts, 5715.930951, 52105.12768, 1000]
    - [expert_policy_rollouts, 5585.651744, 48601.68845, 1000]
    - [expert_policy_rollouts, 5588.122432, 48590.28336, 1000]
    - [expert_policy_rollouts, 5644.324053, 49724.7144, 1000]
    - [expert_policy_rollouts, 5592.972003, 48636.76011, 1000]
    - [expert_policy_rollouts, 5644.175305, 49814.30985, 1000]
    - [expert_policy_rollouts, 5653.833459, 50091.02757, 1000]
    - [expert_policy_rollouts, 5665.017827, 50797.45863, 1000]
    - [non_expert_policy_rollouts, 2253.048671, -3837.337977, 1000]
    - [non_expert_policy_rollouts, 2483.141071, -1669.769259, 1000]
    - [non_expert_policy_rollouts, 2309.817851, -3293.416348, 1000]
    - [non_expert_policy_rollouts, 2513.220534, -1315.185974, 1000]
    - [non_expert_policy_rollouts, 2465.522603, -1736.724232, 1000]
    - [non_expert_policy_rollouts, 2499.323622, -1644.415437, 1000]
    - [non_expert_policy_rollouts, 2344.729081, -3054.481775, 1000]
    - [non_expert_policy_rollouts, 2428.871368, -2069.381333, 1000]
    - [non_expert_policy_rollouts, 2145.040223, -4991.927982, 1000]
    - [non_expert_policy_rollouts, 2074.018536, -5421.182242, 1000]
    - [non_expert_policy_rollouts, 2282.095231, -3784.697987, 1000]
    - [non_expert_policy_rollouts, 2145.208294, -4966.108442, 1000]
    - [non_expert_policy_rollouts, 2158.284768, -4704.635856, 1000]
    - [non_expert_policy_rollouts, 2288.684121, -3447.459856, 1000]
    - [non_expert_policy_rollouts, 2196.601662, -4315.592494, 1000]
    - [non_expert_policy_rollouts, 2318.664154, -3335.524849, 1000]
    - [non_expert_policy_rollouts, 2517.207544, -1201.115323, 1000]
    - [non_expert_policy_rollouts, 2461.692137, -2053.802578, 1000]
    - [non_expert_policy_rollouts, 2386.111393, -2589.167957, 1000]
    - [non_expert_policy_rollouts, 2273.439479, -3735.757218, 1000]
    - [non_expert_policy_rollouts, 2242.363703, -4033.96327, 1000]
    - [non_expert_policy_rollouts, 2142.991051, -4812.612921, 1000]
    - [non_expert_policy_rollouts, 2438.816749, -1937.870153, 1000]
    - [non_expert_policy_rollouts, 2454.872169, -2073.453033, 1000]
    - [non_expert_policy_rollouts, 2418.473596, -2280.519484, 1000]
    - [non_expert_policy_rollouts, 2325.415514, -3362.521821, 1000]
    - [non_expert_policy_rollouts, 2312.599291, -3366.079251, 1000]
    - [non_expert_policy_rollouts, 2246.085948, -3986.460378, 1000]
    - [non_expert_policy_rollouts, 2529.234624, -1334.84059, 1000]
    - [non_expert_policy_rollouts, 2019.626094, -6151.630097, 1000]
    - [non_expert_policy_rollouts, 2448.147397, -1882.604802, 1000]
    - [non_expert_policy_rollouts, 2373.906265, -2745.926966, 1000]
    - [non_expert_policy_rollouts, 2512.893303, -1315.01357, 1000]
    - [non_expert_policy_rollouts, 2567.304522, -884.3477823, 1000]
    - [non_expert_policy_rollouts, 2393.302011, -2589.029379, 1000]
    - [non_expert_policy_rollouts, 2209.172466, -4392.8165, 1000]
    - [non_expert_policy_rollouts, 2268.69878, -3872.144509, 1000]
    - [non_expert_policy_rollouts, 2368.124592, -2943.53087, 1000]
    - [non_expert_policy_rollouts, 2257.219707, -3784.381177, 1000]
    - [non_expert_policy_rollouts, 2162.927422, -4845.534145, 1000]
    - [non_expert_policy_rollouts, 2493.436446, -1684.849018, 1000]
    - [non_expert_policy_rollouts, 2439.904089, -2096.967324, 1000]
    - [non_expert_policy_rollouts, 2346.71562, -2890.637222, 1000]
    - [non_expert_policy_rollouts, 2524.365043, -1250.569533, 1000]
    - [non_expert_policy_rollouts, 2300.059187, -3492.313576, 1000]
    - [non_expert_policy_rollouts, 2361.521203, -2710.361205, 1000]
    - [non_expert_policy_rollouts, 2215.7994, -4278.030824, 1000]
    - [non_expert_policy_rollouts, 2430.059884, -2027.456356, 1000]
    - [non_expert_policy_rollouts, 2502.801995, -1462.806266, 1000]
    - [non_expert_policy_rollouts, 2230.398827, -4100.394449, 1000]
    - [learner_rollouts, 5623.236178, 50779.61779, 1000]
    - [learner_rollouts, 5682.085782, 52827.48795, 1000]
    - [learner_rollouts, 5759.954843, 54619.66999, 1000]
    - [learner_rollouts, 5764.168679, 54939.65483, 1000]
    - [learner_rollouts, 5569.371066, 49893.62046, 1000]
    - [learner_rollouts, 5793.638363, 55646.99698, 1000]
    - [learner_rollouts, 5614.766418, 51076.70911, 1000]
    - [learner_rollouts, 5804.282059, 56163.94828, 1000]
    - [learner_rollouts, 5705.30025, 53485.04857, 1000]
    - [learner_rollouts, 5737.046085, 54235.84831, 1000]
    - [learner_rollouts, 5710.051234, 53392.62808, 1000]
    - [learner_rollouts, 5750.742641, 54727.71308, 1000]
    - [learner_rollouts, 5626.668072, 50891.04227, 1000]
    - [learner_rollouts, 5735.196295, 53936.32854, 1000]
    - [learner_rollouts, 5598.844242, 50193.82502, 1000]
    - [learner_rollouts, 5672.332261, 52726.40816, 1000]
    - [learner_rollouts, 5806.618565, 56154.50548, 1000]
    - [learner_rollouts, 5730.197429, 54020.33459, 1000]
    - [learner_rollouts, 5720.616007, 53968.63209, 1000]
    - [learner_rollouts, 5626.06939, 51274.35703, 1000]
    - [learner_rollouts, 5571.466904, 49961.58676, 1000]
    - [learner_rollouts, 5740.851905, 54315.12789, 1000]
    - [learner_rollouts, 5704.347935, 53529.06176, 1000]
    - [learner_rollouts, 5673.74476, 52611.61549, 1000]
    - [learner_rollouts, 5663.527009, 52562.31608, 1000]
    - [learner_rollouts, 5736.459486, 54226.7636, 1000]
    - [learner_rollouts, 5628.526446, 51536.97611, 1000]
    - [learner_rollouts, 5689.617236, 53141.63674, 1000]
    - [learner_rollouts, 5786.290805, 55332.86624, 1000]
    - [learner_rollouts, 5690.671765, 52575.24328, 1000]
    - [learner_rollouts, 5620.328356, 50917.01111, 1000]
    - [learner_rollouts, 5779.407863, 55557.8698, 1000]
    - [learner_rollouts, 5722.507406, 53789.16891, 1000]
    - [learner_rollouts, 5556.313708, 49220.54892, 1000]
    - [learner_rollouts, 5614.475764, 50748.39326, 1000]
    - [learner_rollouts, 5706.952957, 53632.49376, 1000]
    - [learner_rollouts, 5724.257144, 53282.58854, 1000]
    - [learner_rollouts, 5769.334973, 55313.98038, 1000]
    - [learner_rollouts, 5605.804235, 50928.4227, 1000]
    - [learner_rollouts, 5656.241031, 51966.62987, 1000]
    - [learner_rollouts, 5555.207741, 49527.42125, 1000]
    - [learner_rollouts, 5694.432041, 53445.14417, 1000]
    - [learner_rollouts, 5696.378179, 52857.55364, 1000]
    - [learner_rollouts, 5665.5295, 52239.49577, 1000]
    - [learner_rollouts, 5615.480501, 50941.30206, 1000]
    - [learner_rollouts, 5743.519177, 53794.78997, 1000]
    - [learner_rollouts, 5897.890125, 58576.66019, 1000]
    - [learner_rollouts, 5728.836562, 54045.12606, 1000]
    - [learner_rollouts, 5729.737305, 54056.60048, 1000]
    - [learner_rollouts, 5719.30651, 54375.25744, 1000]
wasserstein:
  w1: 0.6988844398
  w2: 0.7319248444
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 11.96975665
