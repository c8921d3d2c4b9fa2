# treward evaluate --reward half_cheetah_s6000_kept/reward.yaml --policy half_cheetah_s6000_kept/policy.bin --bag bags/half_cheetah_s6000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
ground_truth: true
reward_expression: -26.63*rootz + 1.281*bthigh + 101.6*rootx_vel + 25.82*rootz*bthigh - 233.4*rootz*rootx_vel - 31.46*bthigh*rootx_vel + 83.54*rootz*bthigh*rootx_vel - 3.425*fshin - 10.48*rootz*fshin - 11.75*bthigh*fshin - 12.84*rootz*bthigh*fshin + 0.7746*ffoot_vel + 25.62*fshin_vel^2 + 228.8*rootx_vel*fshin_vel^2 - 11.87*bthigh_vel*fshin_vel + 8.534*bthigh_vel^2 + 76.5*rootx_vel*bthigh_vel^2 - 112.2*rootx_vel*bthigh_vel*bshin_vel + 34.78*fthigh*rootx_vel + 57.49*rootx_vel^2
reward_parameters: 20
config:
  protocol: gymnasium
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
  policy_file: half_cheetah_s6000_kept/policy.bin
  pooled:
    episodes: 30
    return_mean: 4772.285914
    return_std: 96.43630959
    mean_x_velocity: 5.220974683
    mean_length: 1000
  std_of_seed_means: 43.26145211
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4782.995624
        return_std: 77.4094223
        mean_x_velocity: 5.231385395
        mean_length: 1000
        returns: [4694.280422, 4685.10498, 4706.12948, 4785.399033, 4708.622761, 4815.058941, 4792.174676, 4867.928043, 4867.608673, 4907.649236]
        x_velocities: [5.145608884, 5.13470653, 5.154942744, 5.231560615, 5.157117484, 5.264971269, 5.239380151, 5.315396452, 5.315574502, 5.35459532]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4819.097201
        return_std: 86.55295103
        mean_x_velocity: 5.26720167
        mean_length: 1000
        returns: [4980.597753, 4792.048095, 4744.758611, 4750.660191, 4829.218089, 4826.294553, 4830.801202, 4900.699384, 4881.321213, 4654.57292]
        x_velocities: [5.428730494, 5.237257153, 5.194301792, 5.197648492, 5.278901816, 5.276782566, 5.277675005, 5.348483426, 5.330741939, 5.101494019]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 4714.764916
        return_std: 93.81680932
        mean_x_velocity: 5.164336982
        mean_length: 1000
        returns: [4846.60413, 4817.415335, 4731.756487, 4668.424966, 4834.945339, 4548.12152, 4735.879105, 4692.108448, 4668.929193, 4603.464637]
        x_velocities: [5.297632266, 5.267146617, 5.184838433, 5.117645648, 5.283361526, 4.998900218, 5.18504628, 5.139786176, 5.118555824, 5.050456834]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: data/policies/half_cheetah_expert.bin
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
  return_mean: 5245.605942
  return_std: 99.91324453
expert_reference: expert_demos
expert_return: 5245.605942
return_ratio: 0.9097682835
learned_return_gap: 4480.835353
correlation:
  pearson: 0.9966182476
  pearson_without_learner: 0.9997176414
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 98100.50819, 1000]
    - [expert_policy_rollouts, 5516.444315, 95695.87877, 1000]
    - [expert_policy_rollouts, 5705.221824, 100559.0425, 1000]
    - [expert_policy_rollouts, 5535.580375, 96668.6636, 1000]
    - [expert_policy_rollouts, 5693.466849, 99872.93994, 1000]
    - [expert_policy_rollouts, 5525.734575, 96873.64664, 1000]
    - [expert_policy_rollouts, 5495.14379, 94692.39065, 1000]
    - [expert_policy_rollouts, 5663.237617, 99598.83679, 1000]
    - [expert_policy_rollouts, 5574.007402, 96582.62115, 1000]
    - [expert_policy_rollouts, 5575.568602, 97148.22953, 1000]
    - [expert_policy_rollouts, 5382.354018, 91855.74976, 1000]
    - [expert_policy_rollouts, 5637.947771, 98591.78387, 1000]
    - [expert_policy_rollouts, 5633.585168, 98485.99277, 1000]
    - [expert_policy_rollouts, 5714.946025, 100392.8692, 1000]
    - [expert_policy_rollouts, 5591.384995, 98735.11633, 1000]
    - [expert_policy_rollouts, 5620.163879, 98585.18582, 1000]
    - [expert_policy_rollouts, 5685.453349, 99795.24961, 1000]
    - [expert_policy_rollouts, 5700.89128, 100363.8824, 1000]
    - [expert_policy_rollouts, 5620.805973, 98718.10445, 1000]
    - [expert_policy_rollouts, 5675.758826, 99768.76308, 1000]
    - [expert_policy_rollouts, 5658.891706, 99922.87473, 1000]
    - [expert_policy_rollouts, 5682.468694, 100007.7683, 1000]
    - [expert_policy_rollouts, 5630.423941, 98840.46904, 1000]
    - [expert_policy_rollouts, 5615.643035, 97992.7158, 1000]
    - [expert_policy_rollouts, 5527.276105, 95669.94395, 1000]
    - [expert_policy_rollouts, 5542.543462, 96493.50396, 1000]
    - [expert_policy_rollouts, 5606.505707, 97602.65815, 1000]
    - [expert_policy_rollouts, 5593.955701, 97912.49988, 1000]
    - [expert_policy_rollouts, 5660.693622, 99610.06817, 1000]
    - [expert_policy_rollouts, 5607.383154, 98147.27533, 1000]
    - [expert_policy_rollouts, 5701.912259, 100815.7697, 1000]
    - [expert_policy_rollouts, 5587.315214, 97412.47699, 1000]
    - [expert_policy_rollouts, 5580.017276, 97325.18737, 1000]
    - [expert_policy_rollouts, 5577.410829, 96581.4964, 1000]
    - [expert_policy_rollouts, 5658.118261, 98733.974, 1000]
    - [expert_policy_rollouts, 5626.344991, 98339.53973, 1000]
    - [expert_policy_rollouts, 5572.835391, 96856.90135, 1000]
    - [expert_policy_rollouts, 5649.156632, 98739.9805, 1000]
    - [expert_policy_rollouts, 5675.92379, 99453.52984, 1000]
    - [expert_policy_rollouts, 5651.796395, 99851.35791, 1000]
    - [expert_policy_rollouts, 5651.299773, 99556.90073, 1000]
    - [expert_policy_rollouts, 5563.935557, 97467.69825, 1000]
    - [expert_policy_rollouts, 5715.930951, 100593.494, 1000]
    - [expert_policy_rollouts, 5585.651744, 97497.86509, 1000]
    - [expert_policy_rollouts, 5588.122432, 96795.86051, 1000]
    - [expert_policy_rollouts, 5644.324053, 99611.46862, 1000]
    - [expert_policy_rollouts, 5592.972003, 97720.50446, 1000]
    - [expert_policy_rollouts, 5644.175305, 99549.90833, 1000]
    - [expert_policy_rollouts, 5653.833459, 99173.64723, 1000]
    - [expert_policy_rollouts, 5665.017827, 99628.74601, 1000]
    - [non_expert_demos, 2171.148132, 9829.601822, 1000]
    - [non_expert_demos, 2174.225316, 9886.396368, 1000]
    - [non_expert_demos, 2008.584952, 6737.008789, 1000]
    - [non_expert_demos, 2151.377709, 9529.834529, 1000]
    - [non_expert_demos, 2475.883867, 15060.119, 1000]
    - [non_expert_demos, 2172.230392, 9716.743467, 1000]
    - [non_expert_demos, 2229.531217, 11651.46458, 1000]
    - [non_expert_demos, 2037.43295, 7956.831208, 1000]
    - [non_expert_demos, 2098.004329, 9001.277061, 1000]
    - [non_expert_demos, 2168.754954, 9891.662552, 1000]
    - [non_expert_demos, 2401.300571, 13929.64947, 1000]
    - [non_expert_demos, 2579.145265, 17593.86375, 1000]
    - [non_expert_demos, 418.1852666, -29880.97506, 1000]
    - [non_expert_demos, 2166.77641, 9572.008, 1000]
    - [non_expert_demos, 2237.998248, 10658.829, 1000]
    - [non_expert_demos, 2194.140082, 10047.30545, 1000]
    - [non_expert_demos, 2395.443547, 13643.32653, 1000]
    - [non_expert_demos, 2247.880142, 10356.97186, 1000]
    - [non_expert_demos, 2220.51483, 10595.69909, 1000]
    - [non_expert_demos, 2076.035735, 8253.440546, 1000]
    - [learner_rollouts, 4929.85191, 84561.24004, 1000]
    - [learner_rollouts, 4732.103111, 79539.79183, 1000]
    - [learner_rollouts, 5073.486313, 88521.56382, 1000]
    - [learner_rollouts, 4784.24681, 80899.50485, 1000]
    - [learner_rollouts, 4553.19779, 75719.92145, 1000]
    - [learner_rollouts, 4817.220902, 82664.5241, 1000]
    - [learner_rollouts, 5072.764263, 88805.54056, 1000]
    - [learner_rollouts, 4770.020745, 81108.42341, 1000]
    - [learner_rollouts, 4618.153908, 76888.02567, 1000]
    - [learner_rollouts, 5074.905771, 88797.64506, 1000]
    - [learner_rollouts, 4694.960742, 78699.3175, 1000]
    - [learner_rollouts, 4940.501803, 84907.09821, 1000]
    - [learner_rollouts, 4792.809963, 81396.66806, 1000]
    - [learner_rollouts, 4867.644447, 83250.45667, 1000]
    - [learner_rollouts, 4720.366241, 79918.86314, 1000]
    - [learner_rollouts, 4729.508432, 80227.66521, 1000]
    - [learner_rollouts, 4806.555822, 83030.8645, 1000]
    - [learner_rollouts, 4789.665994, 81448.07874, 1000]
    - [learner_rollouts, 4947.711766, 85959.72833, 1000]
    - [learner_rollouts, 4718.811953, 79404.05904, 1000]
    - [learner_rollouts, 4674.895622, 78350.85104, 1000]
    - [learner_rollouts, 4767.04675, 80829.37528, 1000]
    - [learner_rollouts, 4850.361188, 83226.72386, 1000]
    - [learner_rollouts, 4818.778605, 83142.39877, 1000]
    - [learner_rollouts, 4623.546602, 77150.13398, 1000]
    - [learner_rollouts, 4811.923198, 82563.48759, 1000]
    - [learner_rollouts, 4725.033556, 79558.95676, 1000]
    - [learner_rollouts, 4706.652492, 79440.41326, 1000]
    - [learner_rollouts, 4805.169936, 82215.73088, 1000]
    - [learner_rollouts, 5039.808727, 88164.84936, 1000]
    - [learner_rollouts, 5100.750089, 89782.99247, 1000]
    - [learner_rollouts, 4772.055621, 80343.11953, 1000]
    - [learner_rollouts, 5013.172048, 86553.33128, 1000]
    - [learner_rollouts, 4736.427572, 80429.12249, 1000]
    - [learner_rollouts, 4868.821564, 83187.82037, 1000]
    - [learner_rollouts, 4729.428743, 80451.57569, 1000]
    - [learner_rollouts, 4780.066839, 81010.61708, 1000]
    - [learner_rollouts, 4588.070509, 75702.29487, 1000]
    - [learner_rollouts, 4796.273035, 81983.85043, 1000]
    - [learner_rollouts, 4767.452325, 80634.00235, 1000]
    - [learner_rollouts, 4892.174371, 83832.91788, 1000]
    - [learner_rollouts, 4529.54206, 74106.98246, 1000]
    - [learner_rollouts, 4650.211814, 78246.44241, 1000]
    - [learner_rollouts, 4894.057368, 84457.25122, 1000]
    - [learner_rollouts, 4715.495812, 80091.55977, 1000]
    - [learner_rollouts, 4788.220422, 81591.96091, 1000]
    - [learner_rollouts, 4605.361345, 76830.04589, 1000]
    - [learner_rollouts, 4747.188075, 79644.42501, 1000]
    - [learner_rollouts, 4740.868766, 80496.18469, 1000]
    - [learner_rollouts, 4773.218746, 80292.60836, 1000]
    - [learner_rollouts, 4678.661911, 78664.98598, 1000]
    - [learner_rollouts, 4890.560352, 84018.57816, 1000]
    - [learner_rollouts, 4686.381923, 78754.61855, 1000]
    - [learner_rollouts, 4762.325953, 79879.50479, 1000]
    - [learner_rollouts, 4700.526112, 79133.68632, 1000]
    - [learner_rollouts, 4627.237659, 77442.51111, 1000]
    - [learner_rollouts, 4633.966657, 76900.57437, 1000]
    - [learner_rollouts, 4756.206156, 79930.69141, 1000]
    - [learner_rollouts, 4837.63205, 82983.78825, 1000]
    - [learner_rollouts, 4639.873319, 77384.27114, 1000]
    - [learner_rollouts, 4797.941797, 81828.42417, 1000]
    - [learner_rollouts, 4571.466372, 76005.56196, 1000]
    - [learner_rollouts, 4712.226278, 79364.48979, 1000]
    - [learner_rollouts, 4762.402, 80642.20217, 1000]
    - [learner_rollouts, 4716.091506, 79300.03983, 1000]
    - [learner_rollouts, 4733.485616, 79711.2395, 1000]
    - [learner_rollouts, 4650.34874, 78090.57506, 1000]
    - [learner_rollouts, 4906.842303, 84624.50473, 1000]
    - [learner_rollouts, 4916.887238, 84967.2822, 1000]
    - [learner_rollouts, 4724.781166, 79485.30851, 1000]
    - [learner_rollouts, 4901.445566, 84691.2031, 1000]
    - [learner_rollouts, 4903.591852, 85034.33854, 1000]
    - [learner_rollouts, 4848.792621, 83124.12465, 1000]
    - [learner_rollouts, 4831.785096, 82173.69946, 1000]
    - [learner_rollouts, 4740.694999, 80016.95775, 1000]
    - [learner_rollouts, 4683.918701, 78600.50622, 1000]
    - [learner_rollouts, 4735.667458, 80644.45216, 1000]
    - [learner_rollouts, 4786.694823, 81057.61076, 1000]
    - [learner_rollouts, 4931.202116, 85392.12632, 1000]
    - [learner_rollouts, 4953.673861, 86040.5449, 1000]
wasserstein:
  w1: 0.473954978
  w2: 0.5198672494
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does
  summary: does what the demos do (its base covers 0.92 x the demos' distance per episode (rootx_vel 5.20, the demos' 5.63); episodes 1000 steps, the demos' 1000; largest gap rooty 0.47 spreads)
  largest_gap: 0.4707202584
  largest_gap_state: rooty
  mean_gap: 0.2040794478
  demos_against_demos_gap: 0.04341621675
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 1000
  length_ratio: 1
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 5.625556057
  speed: 5.197798244
  progress_ratio: 0.9239616832
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rooty, 0.4707202584, 0.04095302248, 0.1274984524, 0.1838875442]
    - [bfoot, 0.4248347843, 0.2246995308, 0.0639508623, 0.3783800282]
    - [ffoot, 0.3864356712, 0.3441902761, 0.2577969108, 0.2235961307]
    - [rootx_vel, 0.3477172893, 5.197798244, 5.625556057, 1.237188479]
    - [ffoot_vel, 0.2307873735, 0.335436404, 0.1750724438, 5.797947665]
    - [fthigh_vel, 0.2251080468, -0.1064132647, -0.04189623873, 6.979001583]
    - [fthigh, 0.1940951295, 0.3744053574, 0.353005543, 0.24353347]
    - [bthigh, 0.1839506133, 0.03400278606, 0.02011269722, 0.3904048913]
    - [bshin, 0.168035589, 0.06862954721, 0.009881395717, 0.3640340347]
    - [rootz, 0.1647353131, -0.05179368055, -0.04356694525, 0.05445796565]
    - [fshin, 0.1119959564, -0.01336612759, 0.01599063821, 0.4860967819]
    - [bthigh_vel, 0.1116432054, -0.5248508863, -0.3127870962, 12.30251719]
    - [bfoot_vel, 0.11150679, 0.1982548187, 0.2366800951, 11.4208552]
    - [fshin_vel, 0.102662341, 0.6036154657, 0.4394662759, 15.52831372]
    - [bshin_vel, 0.08706022909, 0.0004890342323, 0.02148966252, 9.632695087]
    - [rooty_vel, 0.07473209125, -0.126506949, -0.08931695671, 1.705039716]
    - [rootz_vel, 0.07332993055, -0.1204441495, -0.07594766264, 0.6136630241]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.44 x the demos' distance per episode (rootx_vel 2.49, the demos' 5.63), below 0.80; largest gap rootx_vel 2.53 spreads, beyond 2.00: it moves otherwise than the demos; next rooty 1.17, rootz 1.04; demos against demos 0.04"
  largest_gap: 2.53092494
  largest_gap_state: rootx_vel
  mean_gap: 0.5565443071
  demos_against_demos_gap: 0.04341621675
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 1000
  length_ratio: 1
  min_length_ratio: 0.8
  episodes: 20
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 5.625556057
  speed: 2.49432488
  progress_ratio: 0.4433917029
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootx_vel, 2.53092494, 2.49432488, 5.625556057, 1.237188479]
    - [rooty, 1.168445781, 0.2081458077, 0.1274984524, 0.1838875442]
    - [rootz, 1.043152403, -0.02383639105, -0.04356694525, 0.05445796565]
    - [ffoot, 0.7776625644, 0.08413406894, 0.2577969108, 0.2235961307]
    - [fthigh, 0.6557606495, 0.1959254617, 0.353005543, 0.24353347]
    - [rootz_vel, 0.6368502872, -0.03049329734, -0.07594766264, 0.6136630241]
    - [fshin_vel, 0.3814080976, 0.1804612641, 0.4394662759, 15.52831372]
    - [bthigh, 0.3390489663, 0.1510277654, 0.02011269722, 0.3904048913]
    - [fshin, 0.338726551, -0.1321447629, 0.01599063821, 0.4860967819]
    - [ffoot_vel, 0.2924717686, -0.02960994514, 0.1750724438, 5.797947665]
    - [bthigh_vel, 0.2705505427, 0.03716949875, -0.3127870962, 12.30251719]
    - [fthigh_vel, 0.2593968332, -0.0161755397, -0.04189623873, 6.979001583]
    - [bfoot, 0.1912903944, 0.1343032715, 0.0639508623, 0.3783800282]
    - [bshin, 0.1850129159, 0.03433216021, 0.009881395717, 0.3640340347]
    - [bshin_vel, 0.157767831, -0.136851516, 0.02148966252, 9.632695087]
    - [rooty_vel, 0.1408545334, -0.03930075126, -0.08931695671, 1.705039716]
    - [bfoot_vel, 0.09192816256, 0.1714432868, 0.2366800951, 11.4208552]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
expert_policy_verdict:
  verdict: does
  summary: does what the demos do (its base covers 1.07 x the demos' distance per episode (rootx_vel 6.03, the demos' 5.63); episodes 1000 steps, the demos' 1000; largest gap rootx_vel 0.33 spreads)
  largest_gap: 0.3292003508
  largest_gap_state: rootx_vel
  mean_gap: 0.07392845291
  demos_against_demos_gap: 0.04341621675
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 1000
  length_ratio: 1
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 5.625556057
  speed: 6.032838939
  progress_ratio: 1.072398689
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootx_vel, 0.3292003508, 6.032838939, 5.625556057, 1.237188479]
    - [rootz, 0.09663531469, -0.04459960992, -0.04356694525, 0.05445796565]
    - [ffoot, 0.09356325474, 0.278139162, 0.2577969108, 0.2235961307]
    - [rooty, 0.07932561764, 0.1180417835, 0.1274984524, 0.1838875442]
    - [bfoot_vel, 0.06929499833, 0.3567911849, 0.2366800951, 11.4208552]
    - [fshin_vel, 0.06739958981, 0.4550554619, 0.4394662759, 15.52831372]
    - [fthigh_vel, 0.06609774102, 0.01097976699, -0.04189623873, 6.979001583]
    - [fshin, 0.06469939421, 0.01827346275, 0.01599063821, 0.4860967819]
    - [ffoot_vel, 0.06293180403, 0.3923800019, 0.1750724438, 5.797947665]
    - [bfoot, 0.05441212405, 0.0713872682, 0.0639508623, 0.3783800282]
    - [rootz_vel, 0.05127782216, -0.08228951371, -0.07594766264, 0.6136630241]
    - [bshin, 0.04677220865, 0.003581029598, 0.009881395717, 0.3640340347]
    - [bthigh_vel, 0.04429815961, -0.3857933418, -0.3127870962, 12.30251719]
    - [fthigh, 0.04348028035, 0.3497749071, 0.353005543, 0.24353347]
    - [bthigh, 0.0364175963, 0.01829646036, 0.02011269722, 0.3904048913]
    - [bshin_vel, 0.03369644622, 0.05321166881, 0.02148966252, 9.632695087]
    - [rooty_vel, 0.01728099689, -0.1049977697, -0.08931695671, 1.705039716]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
wall_s: 10.15190974
evaluated_run:
  directory: half_cheetah_s6000_kept
  state: done
  completed_iterations: 75
