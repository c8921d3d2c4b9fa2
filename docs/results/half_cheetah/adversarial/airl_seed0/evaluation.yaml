# treward evaluate --reward runs/hc_airl_s0/discriminator.bin --policy runs/hc_airl_s0/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: AIRL f(s, s') = g(s) + 0.99 h(s') - h(s), g and h MLPs 17-64-64-1, recovered reward g(s), 10754 parameters
reward_parameters: 10754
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
  policy_file: runs/hc_airl_s0/policy.bin
  pooled:
    episodes: 30
    return_mean: -345.6486026
    return_std: 0.6742084448
    mean_x_velocity: -0.001403503065
    mean_length: 1000
  std_of_seed_means: 0.2687379745
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -345.5510165
        return_std: 0.3835916612
        mean_x_velocity: -0.001322875527
        mean_length: 1000
        returns: [-345.9172021, -345.8762486, -345.7809816, -344.9827791, -345.6201713, -345.5598296, -345.9260458, -345.2451109, -344.8051277, -345.7966681]
        x_velocities: [-0.001635457478, -0.001598976811, -0.001527941308, -0.0007976850207, -0.001424012687, -0.001302865781, -0.001647047972, -0.00108227923, -0.0006236135028, -0.001588875482]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -346.0154961
        return_std: 0.7069061303
        mean_x_velocity: -0.001745407394
        mean_length: 1000
        returns: [-346.3951482, -344.7775925, -346.195945, -346.5382414, -347.2007758, -346.3363704, -345.1006771, -346.4856744, -345.4241443, -345.7003917]
        x_velocities: [-0.00211729047, -0.0005901686878, -0.001861137234, -0.002290732444, -0.002945927813, -0.00205414964, -0.0008620173572, -0.002121770722, -0.00113526128, -0.001475618293]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: -345.3792953
        return_std: 0.7072142141
        mean_x_velocity: -0.001142226274
        mean_length: 1000
        returns: [-344.5406629, -345.0459534, -345.7665332, -346.2219717, -345.9794553, -344.7439448, -345.4917759, -344.2658882, -345.2232338, -346.5135338]
        x_velocities: [-0.0003596260744, -0.0008137819486, -0.001620870047, -0.001936460708, -0.001768357246, -0.000416836573, -0.001328780383, -0.0001102148957, -0.0008979633802, -0.002169371487]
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
return_ratio: -0.06571052991
correlation:
  pearson: 0.5401619184
  pearson_without_learner: 0.9988759539
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 12647.17385, 1000]
    - [expert_policy_rollouts, 5516.444315, 11950.75926, 1000]
    - [expert_policy_rollouts, 5705.221824, 13018.48075, 1000]
    - [expert_policy_rollouts, 5535.580375, 12225.74865, 1000]
    - [expert_policy_rollouts, 5693.466849, 13027.58618, 1000]
    - [expert_policy_rollouts, 5525.734575, 12168.34892, 1000]
    - [expert_policy_rollouts, 5495.14379, 11828.63988, 1000]
    - [expert_policy_rollouts, 5663.237617, 12736.43982, 1000]
    - [expert_policy_rollouts, 5574.007402, 12388.30237, 1000]
    - [expert_policy_rollouts, 5575.568602, 12427.86695, 1000]
    - [expert_policy_rollouts, 5382.354018, 11263.29631, 1000]
    - [expert_policy_rollouts, 5637.947771, 12443.0118, 1000]
    - [expert_policy_rollouts, 5633.585168, 12742.18679, 1000]
    - [expert_policy_rollouts, 5714.946025, 13184.60845, 1000]
    - [expert_policy_rollouts, 5591.384995, 12321.63693, 1000]
    - [expert_policy_rollouts, 5620.163879, 12661.29638, 1000]
    - [expert_policy_rollouts, 5685.453349, 12886.37182, 1000]
    - [expert_policy_rollouts, 5700.89128, 12998.108, 1000]
    - [expert_policy_rollouts, 5620.805973, 12615.0638, 1000]
    - [expert_policy_rollouts, 5675.758826, 12814.7733, 1000]
    - [expert_policy_rollouts, 5658.891706, 12922.81214, 1000]
    - [expert_policy_rollouts, 5682.468694, 12723.25095, 1000]
    - [expert_policy_rollouts, 5630.423941, 12604.51137, 1000]
    - [expert_policy_rollouts, 5615.643035, 12584.23454, 1000]
    - [expert_policy_rollouts, 5527.276105, 11992.34848, 1000]
    - [expert_policy_rollouts, 5542.543462, 12182.36567, 1000]
    - [expert_policy_rollouts, 5606.505707, 12415.543, 1000]
    - [expert_policy_rollouts, 5593.955701, 12366.44743, 1000]
    - [expert_policy_rollouts, 5660.693622, 12923.67292, 1000]
    - [expert_policy_rollouts, 5607.383154, 12357.11928, 1000]
    - [expert_policy_rollouts, 5701.912259, 13039.3942, 1000]
    - [expert_policy_rollouts, 5587.315214, 12034.86655, 1000]
    - [expert_policy_rollouts, 5580.017276, 12246.26742, 1000]
    - [expert_policy_rollouts, 5577.410829, 12513.35889, 1000]
    - [expert_policy_rollouts, 5658.118261, 12995.78558, 1000]
    - [expert_policy_rollouts, 5626.344991, 12699.06358, 1000]
    - [expert_policy_rollouts, 5572.835391, 12098.31566, 1000]
    - [expert_policy_rollouts, 5649.156632, 12559.516, 1000]
    - [expert_policy_rollouts, 5675.92379, 12869.88499, 1000]
    - [expert_policy_rollouts, 5651.796395, 12564.6601, 1000]
    - [expert_policy_rollouts, 5651.299773, 12715.56301, 1000]
    - [expert_policy_rollouts, 5563.935557, 12256.9911, 1000]
    - [expert_policy_rollouts, 5715.930951, 13218.3335, 1000]
    - [expert_policy_rollouts, 5585.651744, 12480.62886, 1000]
    - [expert_policy_rollouts, 5588.122432, 12320.97466, 1000]
    - [expert_policy_rollouts, 5644.324053, 12845.17103, 1000]
    - [expert_policy_rollouts, 5592.972003, 12510.74012, 1000]
    - [expert_policy_rollouts, 5644.175305, 12735.18867, 1000]
    - [expert_policy_rollouts, 5653.833459, 12741.95091, 1000]
    - [expert_policy_rollouts, 5665.017827, 12741.23806, 1000]
    - [non_expert_demos, 2174.461132, -18293.45834, 1000]
    - [non_expert_demos, 2238.504833, -19146.86344, 1000]
    - [non_expert_demos, 2381.159331, -17502.3115, 1000]
    - [non_expert_demos, 2290.359535, -19511.93313, 1000]
    - [non_expert_demos, 2030.073683, -17531.04381, 1000]
    - [non_expert_demos, 2463.701224, -17335.493, 1000]
    - [non_expert_demos, 2285.122749, -17813.75965, 1000]
    - [non_expert_demos, 2283.553456, -18663.76936, 1000]
    - [non_expert_demos, 2126.655732, -17906.86548, 1000]
    - [non_expert_demos, 2286.56797, -17625.17622, 1000]
    - [non_expert_demos, 2312.804213, -18097.61774, 1000]
    - [non_expert_demos, 2064.029238, -17514.81599, 1000]
    - [non_expert_demos, 2453.879998, -16693.86194, 1000]
    - [non_expert_demos, 1957.985227, -19019.96522, 1000]
    - [non_expert_demos, 2253.091117, -18786.46468, 1000]
    - [non_expert_demos, 2369.583829, -16371.80737, 1000]
    - [non_expert_demos, 2397.543881, -17383.21212, 1000]
    - [non_expert_demos, 2465.650439, -15930.15124, 1000]
    - [non_expert_demos, 2194.465919, -17355.70581, 1000]
    - [non_expert_demos, 2262.963228, -18470.42122, 1000]
    - [learner_rollouts, -345.9575635, 470.37639, 1000]
    - [learner_rollouts, -344.8849292, 499.3053518, 1000]
    - [learner_rollouts, -345.1367801, 471.7774709, 1000]
    - [learner_rollouts, -344.9840366, 473.4543157, 1000]
    - [learner_rollouts, -345.5917628, 488.850804, 1000]
    - [learner_rollouts, -345.839162, 498.8026176, 1000]
    - [learner_rollouts, -346.766748, 490.2989551, 1000]
    - [learner_rollouts, -346.5521764, 488.9032652, 1000]
    - [learner_rollouts, -345.6938108, 500.6111651, 1000]
    - [learner_rollouts, -345.8464116, 510.6431519, 1000]
    - [learner_rollouts, -346.2798592, 486.8528115, 1000]
    - [learner_rollouts, -346.5094365, 509.4848065, 1000]
    - [learner_rollouts, -345.0876716, 484.8113348, 1000]
    - [learner_rollouts, -345.0859255, 473.0243235, 1000]
    - [learner_rollouts, -345.7722007, 487.7808308, 1000]
    - [learner_rollouts, -346.0289322, 499.019745, 1000]
    - [learner_rollouts, -346.6182095, 509.7221359, 1000]
    - [learner_rollouts, -345.7877447, 487.3178982, 1000]
    - [learner_rollouts, -345.1519868, 479.6684083, 1000]
    - [learner_rollouts, -345.2196359, 481.5755001, 1000]
    - [learner_rollouts, -344.8698154, 511.2791902, 1000]
    - [learner_rollouts, -345.5217687, 483.7800732, 1000]
    - [learner_rollouts, -345.0476268, 478.8231762, 1000]
    - [learner_rollouts, -344.8494729, 507.1226137, 1000]
    - [learner_rollouts, -345.6364288, 507.2351907, 1000]
    - [learner_rollouts, -344.770259, 492.9707362, 1000]
    - [learner_rollouts, -345.8128289, 486.0758705, 1000]
    - [learner_rollouts, -345.4496377, 489.358095, 1000]
    - [learner_rollouts, -344.9129349, 499.3870032, 1000]
    - [learner_rollouts, -345.2015479, 469.6417186, 1000]
    - [learner_rollouts, -345.5752726, 489.3504377, 1000]
    - [learner_rollouts, -344.8266906, 471.5739973, 1000]
    - [learner_rollouts, -345.8124293, 470.4102711, 1000]
    - [learner_rollouts, -345.1186822, 461.8389469, 1000]
    - [learner_rollouts, -346.7503582, 477.8225749, 1000]
    - [learner_rollouts, -343.8254934, 516.3136423, 1000]
    - [learner_rollouts, -345.1133896, 484.8784261, 1000]
    - [learner_rollouts, -346.5078523, 481.7818927, 1000]
    - [learner_rollouts, -345.2112358, 468.1153204, 1000]
    - [learner_rollouts, -345.2206817, 493.9157258, 1000]
    - [learner_rollouts, -345.0265355, 516.4544512, 1000]
    - [learner_rollouts, -345.9094514, 487.8046074, 1000]
    - [learner_rollouts, -346.446591, 476.7751125, 1000]
    - [learner_rollouts, -345.1668747, 476.6142042, 1000]
    - [learner_rollouts, -345.8791854, 465.9566492, 1000]
    - [learner_rollouts, -344.7396984, 493.7548209, 1000]
    - [learner_rollouts, -345.253237, 503.4610116, 1000]
    - [learner_rollouts, -344.2686239, 490.2848451, 1000]
    - [learner_rollouts, -345.9357972, 477.1704474, 1000]
    - [learner_rollouts, -345.2079497, 512.6464202, 1000]
    - [learner_rollouts, -346.0524536, 505.2238355, 1000]
    - [learner_rollouts, -345.1568987, 465.4238887, 1000]
    - [learner_rollouts, -346.1120066, 466.8140547, 1000]
    - [learner_rollouts, -345.339263, 462.7498054, 1000]
    - [learner_rollouts, -345.9309209, 496.5612544, 1000]
    - [learner_rollouts, -345.7855937, 461.8334523, 1000]
    - [learner_rollouts, -344.7509652, 510.0748537, 1000]
    - [learner_rollouts, -345.0988481, 511.89471, 1000]
    - [learner_rollouts, -345.4213835, 485.3627822, 1000]
    - [learner_rollouts, -345.2305378, 494.5914996, 1000]
    - [learner_rollouts, -345.6044025, 470.2596854, 1000]
    - [learner_rollouts, -347.7452359, 518.1965491, 1000]
    - [learner_rollouts, -346.4574149, 480.7682546, 1000]
    - [learner_rollouts, -346.1694144, 471.3982114, 1000]
    - [learner_rollouts, -345.0148509, 483.3976184, 1000]
    - [learner_rollouts, -345.7724755, 485.2735488, 1000]
    - [learner_rollouts, -345.275546, 477.3906583, 1000]
    - [learner_rollouts, -345.3603863, 505.5824895, 1000]
    - [learner_rollouts, -346.3319015, 468.2486372, 1000]
    - [learner_rollouts, -344.9423033, 472.5358042, 1000]
    - [learner_rollouts, -345.8806917, 477.0422322, 1000]
    - [learner_rollouts, -344.8516911, 489.1639667, 1000]
    - [learner_rollouts, -346.4952914, 500.8023679, 1000]
    - [learner_rollouts, -344.480271, 476.2602298, 1000]
    - [learner_rollouts, -345.3228087, 517.876676, 1000]
    - [learner_rollouts, -345.4864111, 479.2969289, 1000]
    - [learner_rollouts, -345.4793695, 510.5862704, 1000]
    - [learner_rollouts, -345.8512738, 496.4558961, 1000]
    - [learner_rollouts, -344.9354761, 461.0987078, 1000]
    - [learner_rollouts, -345.6470728, 473.5252544, 1000]
wasserstein:
  w1: 8.371296844
  w2: 8.419988806
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std (the discriminator's standardisation)
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 10.75287992
