# treward evaluate --reward runs/strider_seed0/reward.yaml --policy runs/strider_seed0/policy.bin --bag strider/strider_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: strider
task_file: strider/strider.yaml
ground_truth: true
reward_expression: -43.76*front_knee + 58.18*front_knee^2 - 105.4*front_knee^3 - 28.3*back_knee + 116.4*back_knee*front_knee - 140.5*back_knee*front_knee^2 + 38.6*back_knee^2 - 131.2*back_knee^2*front_knee - 19.33*back_knee^3 + 0.1627*back_hip + 4.613*back_hip^2 - 17.12*front_hip
reward_parameters: 12
config:
  protocol: paper
  episodes: 5
  seeds: 1
  seed_base: 3000000
  correlation_trajectories: 150
  wasserstein_states: 1000
  wasserstein_seed: 0
  max_episode_steps: 1000
  terminate_when_unhealthy: false
  actions: stochastic
learner:
  policy_file: runs/strider_seed0/policy.bin
  pooled:
    episodes: 5
    return_mean: -227.7265748
    return_std: 28.3305853
    mean_x_velocity: 0.02959545022
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: -227.7265748
        return_std: 28.3305853
        mean_x_velocity: 0.02959545022
        mean_length: 1000
        returns: [-250.4695147, -196.3917776, -222.1071742, -200.3253791, -269.3390285]
        x_velocities: [0.01714425014, 0.04948372389, 0.02434359629, 0.05329983525, 0.003705845509]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: strider/expert/policy.bin
  pooled:
    episodes: 5
    return_mean: 1702.836908
    return_std: 11.38839741
    mean_x_velocity: 1.906586366
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1702.836908
        return_std: 11.38839741
        mean_x_velocity: 1.906586366
        mean_length: 1000
        returns: [1699.188452, 1700.958557, 1723.794019, 1701.179436, 1689.064078]
        x_velocities: [1.905115642, 1.906616372, 1.920327378, 1.901772915, 1.899099525]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_reference: expert_policy
expert_return: 1702.836908
return_ratio: -0.1337336381
learned_return_gap: -3821.911693
correlation:
  pearson: -0.9934095283
  pearson_without_learner: 0.1905458453
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    learner_rollouts: 100
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 1748.373544, 192101.5415, 1000]
    - [expert_policy_rollouts, 1717.554479, 192205.8153, 1000]
    - [expert_policy_rollouts, 1704.94076, 191971.9568, 1000]
    - [expert_policy_rollouts, 1735.454438, 192097.4447, 1000]
    - [expert_policy_rollouts, 1750.783734, 191506.5578, 1000]
    - [expert_policy_rollouts, 1731.66086, 192204.9878, 1000]
    - [expert_policy_rollouts, 1729.25603, 191959.4872, 1000]
    - [expert_policy_rollouts, 1709.273634, 192181.7934, 1000]
    - [expert_policy_rollouts, 1689.173742, 192068.1764, 1000]
    - [expert_policy_rollouts, 1708.992245, 192138.332, 1000]
    - [expert_policy_rollouts, 1679.614131, 191424.7395, 1000]
    - [expert_policy_rollouts, 1673.393322, 192451.4465, 1000]
    - [expert_policy_rollouts, 1701.07224, 191769.9416, 1000]
    - [expert_policy_rollouts, 1716.702178, 191845.9106, 1000]
    - [expert_policy_rollouts, 1726.990293, 191476.146, 1000]
    - [expert_policy_rollouts, 1715.711091, 191548.9987, 1000]
    - [expert_policy_rollouts, 1714.983994, 191980.3217, 1000]
    - [expert_policy_rollouts, 1745.890574, 191954.2255, 1000]
    - [expert_policy_rollouts, 1676.877516, 192186.3554, 1000]
    - [expert_policy_rollouts, 1718.804676, 192378.1795, 1000]
    - [expert_policy_rollouts, 1670.624439, 191815.9597, 1000]
    - [expert_policy_rollouts, 1709.730837, 192052.8794, 1000]
    - [expert_policy_rollouts, 1702.237778, 191764.909, 1000]
    - [expert_policy_rollouts, 1717.408837, 191951.6016, 1000]
    - [expert_policy_rollouts, 1659.917564, 191897.2166, 1000]
    - [expert_policy_rollouts, 1709.303169, 192193.9834, 1000]
    - [expert_policy_rollouts, 1672.756854, 191706.0713, 1000]
    - [expert_policy_rollouts, 1676.81167, 191803.5465, 1000]
    - [expert_policy_rollouts, 1672.915638, 191669.9849, 1000]
    - [expert_policy_rollouts, 1707.6611, 192215.3739, 1000]
    - [expert_policy_rollouts, 1698.957821, 191855.6293, 1000]
    - [expert_policy_rollouts, 1676.687214, 191631.3351, 1000]
    - [expert_policy_rollouts, 1714.736724, 192495.0377, 1000]
    - [expert_policy_rollouts, 1696.311967, 192221.4423, 1000]
    - [expert_policy_rollouts, 1659.614094, 191937.7877, 1000]
    - [expert_policy_rollouts, 1715.704902, 192294.5593, 1000]
    - [expert_policy_rollouts, 1686.995505, 192188.2707, 1000]
    - [expert_policy_rollouts, 1663.886714, 191992.5591, 1000]
    - [expert_policy_rollouts, 1679.683968, 191434.2879, 1000]
    - [expert_policy_rollouts, 1717.919501, 192013.0195, 1000]
    - [expert_policy_rollouts, 1718.702054, 192275.1189, 1000]
    - [expert_policy_rollouts, 1659.308263, 192164.6825, 1000]
    - [expert_policy_rollouts, 1694.152922, 191689.8838, 1000]
    - [expert_policy_rollouts, 1665.169561, 191992.2111, 1000]
    - [expert_policy_rollouts, 1703.647973, 191996.843, 1000]
    - [expert_policy_rollouts, 1721.406582, 192052.1128, 1000]
    - [expert_policy_rollouts, 1661.34696, 191990.6587, 1000]
    - [expert_policy_rollouts, 1693.665958, 192190.757, 1000]
    - [expert_policy_rollouts, 1651.738967, 191970.8466, 1000]
    - [expert_policy_rollouts, 1751.276653, 192545.0097, 1000]
    - [learner_rollouts, -264.7088694, 195460.2714, 1000]
    - [learner_rollouts, -261.699721, 195479.8339, 1000]
    - [learner_rollouts, -279.8036997, 195323.7406, 1000]
    - [learner_rollouts, -269.9205131, 195459.4587, 1000]
    - [learner_rollouts, -272.0148605, 195444.5993, 1000]
    - [learner_rollouts, -263.6684804, 195488.5394, 1000]
    - [learner_rollouts, -244.041668, 195394.6797, 1000]
    - [learner_rollouts, -259.5496412, 195450.1585, 1000]
    - [learner_rollouts, -274.8860852, 195413.9815, 1000]
    - [learner_rollouts, -246.3931388, 195416.324, 1000]
    - [learner_rollouts, -273.3444403, 195394.8966, 1000]
    - [learner_rollouts, -231.1831175, 195462.4117, 1000]
    - [learner_rollouts, -272.5910733, 195481.6459, 1000]
    - [learner_rollouts, -256.109284, 195443.1394, 1000]
    - [learner_rollouts, -188.1149381, 195577.5026, 1000]
    - [learner_rollouts, -275.4743032, 195361.1112, 1000]
    - [learner_rollouts, -251.1295568, 195505.7712, 1000]
    - [learner_rollouts, -256.8054479, 195472.0146, 1000]
    - [learner_rollouts, -262.316108, 195447.5329, 1000]
    - [learner_rollouts, -275.2664151, 195402.4001, 1000]
    - [learner_rollouts, -274.265378, 195439.9605, 1000]
    - [learner_rollouts, -232.8462971, 195680.7052, 1000]
    - [learner_rollouts, -255.260197, 195453.0681, 1000]
    - [learner_rollouts, -271.3370415, 195411.3262, 1000]
    - [learner_rollouts, -211.3347955, 195477.4192, 1000]
    - [learner_rollouts, -246.9945529, 195393.8022, 1000]
    - [learner_rollouts, -273.3419451, 195435.9997, 1000]
    - [learner_rollouts, -267.652134, 195452.8414, 1000]
    - [learner_rollouts, -234.16085, 195620.7821, 1000]
    - [learner_rollouts, -186.5857368, 195648.8721, 1000]
    - [learner_rollouts, -233.6550739, 195439.7297, 1000]
    - [learner_rollouts, -256.7759455, 195494.7457, 1000]
    - [learner_rollouts, -243.9135717, 195478.7507, 1000]
    - [learner_rollouts, -164.4934351, 195473.8744, 1000]
    - [learner_rollouts, -252.5155878, 195513.5361, 1000]
    - [learner_rollouts, -187.9009651, 195630.5592, 1000]
    - [learner_rollouts, -210.1911475, 195556.3236, 1000]
    - [learner_rollouts, -204.1236334, 195543.515, 1000]
    - [learner_rollouts, -225.1059964, 195528.0382, 1000]
    - [learner_rollouts, -254.1416442, 195541.8842, 1000]
    - [learner_rollouts, -241.7417968, 195410.0597, 1000]
    - [learner_rollouts, -231.5379402, 195735.0973, 1000]
    - [learner_rollouts, -247.9983854, 195476.5599, 1000]
    - [learner_rollouts, -279.0178333, 195402.8054, 1000]
    - [learner_rollouts, -269.1954548, 195412.7545, 1000]
    - [learner_rollouts, -272.5737954, 195429.206, 1000]
    - [learner_rollouts, -262.1578179, 195521.5202, 1000]
    - [learner_rollouts, -180.5410786, 195603.0398, 1000]
    - [learner_rollouts, -248.2156833, 195406.7433, 1000]
    - [learner_rollouts, -273.5004731, 195378.529, 1000]
    - [learner_rollouts, -268.8153856, 195433.328, 1000]
    - [learner_rollouts, -236.196522, 195643.1274, 1000]
    - [learner_rollouts, -218.5064268, 195695.0931, 1000]
    - [learner_rollouts, -277.9626693, 195371.2605, 1000]
    - [learner_rollouts, -266.0875135, 195486.9377, 1000]
    - [learner_rollouts, -182.2810661, 195659.5801, 1000]
    - [learner_rollouts, -263.1366885, 195372.0136, 1000]
    - [learner_rollouts, -231.8924552, 195442.1306, 1000]
    - [learner_rollouts, -260.7223616, 195526.1679, 1000]
    - [learner_rollouts, -274.5788, 195421.3276, 1000]
    - [learner_rollouts, -205.8296077, 195479.609, 1000]
    - [learner_rollouts, -274.5602703, 195425.6023, 1000]
    - [learner_rollouts, -218.2175633, 195467.9196, 1000]
    - [learner_rollouts, -248.761122, 195566.1464, 1000]
    - [learner_rollouts, -270.0788471, 195507.0113, 1000]
    - [learner_rollouts, -276.4484579, 195389.5743, 1000]
    - [learner_rollouts, -279.7785294, 195322.6758, 1000]
    - [learner_rollouts, -258.7306508, 195481.3261, 1000]
    - [learner_rollouts, -274.022369, 195334.844, 1000]
    - [learner_rollouts, -231.7161528, 195440.9506, 1000]
    - [learner_rollouts, -235.6969798, 195605.9048, 1000]
    - [learner_rollouts, -240.4849288, 195494.7533, 1000]
    - [learner_rollouts, -242.3606734, 195426.7131, 1000]
    - [learner_rollouts, -275.0729568, 195403.9948, 1000]
    - [learner_rollouts, -260.7591986, 195393.2551, 1000]
    - [learner_rollouts, -249.2029555, 195564.1033, 1000]
    - [learner_rollouts, -263.7124148, 195471.3295, 1000]
    - [learner_rollouts, -245.7004864, 195554.551, 1000]
    - [learner_rollouts, -201.1656678, 195414.6505, 1000]
    - [learner_rollouts, -280.7893419, 195362.2379, 1000]
    - [learner_rollouts, -160.5289199, 195462.2486, 1000]
    - [learner_rollouts, -232.8972506, 195597.6603, 1000]
    - [learner_rollouts, -253.3232213, 195511.6587, 1000]
    - [learner_rollouts, -236.7174052, 195542.1758, 1000]
    - [learner_rollouts, -237.7320049, 195533.4449, 1000]
    - [learner_rollouts, -276.3547447, 195354.6937, 1000]
    - [learner_rollouts, -243.0421951, 195510.0637, 1000]
    - [learner_rollouts, -275.8892938, 195359.4113, 1000]
    - [learner_rollouts, -275.215243, 195427.685, 1000]
    - [learner_rollouts, -272.3726854, 195393.5236, 1000]
    - [learner_rollouts, -266.0216479, 195463.7428, 1000]
    - [learner_rollouts, -243.3023358, 195554.4831, 1000]
    - [learner_rollouts, -253.4338986, 195569.3242, 1000]
    - [learner_rollouts, -274.5407302, 195370.3524, 1000]
    - [learner_rollouts, -253.9386454, 195418.9353, 1000]
    - [learner_rollouts, -261.4818948, 195512.289, 1000]
    - [learner_rollouts, -270.6213735, 195399.9948, 1000]
    - [learner_rollouts, -245.3984881, 195571.4882, 1000]
    - [learner_rollouts, -268.3565573, 195474.6439, 1000]
    - [learner_rollouts, -217.9257258, 195695.9885, 1000]
wasserstein:
  w1: 0.7366346878
  w2: 0.7488219494
  states_per_set: 1000
  expert_states_available: 49791
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 18.82283373
