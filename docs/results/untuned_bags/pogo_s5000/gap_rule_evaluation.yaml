# treward evaluate --reward runs/pogo_s5000/reward.yaml --policy runs/pogo_s5000/policy.bin --bag robots/pogo/pogo_s5000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: pogo
task_file: examples/robots/pogo/pogo.yaml
ground_truth: true
reward_expression: -25.91*knee - 94.86*knee^2 + 4.525*hip_vel - 0.05847*ankle_vel + 8.36*hip_vel*ankle_vel - 99.96*knee^3 + 21.57*knee*hip_vel + 2.064*knee*ankle_vel - 32.33*knee*hip_vel*ankle_vel - 1.924*rooty + 12.68*hip - 8.44*rooty*hip
reward_parameters: 12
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
  policy_file: runs/pogo_s5000/policy.bin
  pooled:
    episodes: 30
    return_mean: 26.92149343
    return_std: 4.045303525
    mean_x_velocity: -0.09823697325
    mean_length: 29.9
  std_of_seed_means: 0.6383749902
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 27.18107848
        return_std: 3.60688565
        mean_x_velocity: -0.09868305778
        mean_length: 30.2
        returns: [30.59724466, 23.47185898, 26.15005238, 35.7635209, 27.85855792, 25.26808695, 22.58366045, 27.03524305, 25.15353208, 27.92902747]
        x_velocities: [-0.09913006034, -0.09624415603, -0.09728709688, -0.1049806036, -0.1003595306, -0.09659916413, -0.09564418117, -0.09784974721, -0.1006526495, -0.09808338844]
        lengths: [34, 26, 29, 40, 31, 28, 25, 30, 28, 31]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 26.04287139
        return_std: 3.583498333
        mean_x_velocity: -0.09766357103
        mean_length: 28.9
        returns: [29.73458455, 25.22711227, 25.28486389, 21.57293523, 26.13144487, 23.505419, 21.70216481, 25.29088236, 34.05318512, 27.92612183]
        x_velocities: [-0.09800291396, -0.09800701406, -0.09600033462, -0.1001164557, -0.09792169963, -0.09495755849, -0.09472837696, -0.0957848992, -0.1029260221, -0.0981904356]
        lengths: [33, 28, 28, 24, 29, 26, 24, 28, 38, 31]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 27.54053042
        return_std: 4.692524858
        mean_x_velocity: -0.09836429095
        mean_length: 30.6
        returns: [27.01337113, 26.13939116, 20.83479959, 36.63445728, 29.70811504, 34.87525982, 27.05791417, 24.35634525, 23.49679255, 25.28885824]
        x_velocities: [-0.09856724994, -0.09764340204, -0.09311819935, -0.1055466149, -0.09879975336, -0.1048301221, -0.09708818224, -0.09689824151, -0.0952887626, -0.09586238153]
        lengths: [30, 29, 23, 41, 33, 39, 30, 27, 26, 28]
expert_policy:
  policy_file: examples/robots/pogo/pogo_expert.bin
  pooled:
    episodes: 30
    return_mean: 1758.097542
    return_std: 6.894516087
    mean_x_velocity: 0.7591105656
    mean_length: 1000
  std_of_seed_means: 1.793488279
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1760.595095
        return_std: 5.553132538
        mean_x_velocity: 0.7616093839
        mean_length: 1000
        returns: [1759.162086, 1752.094409, 1771.613137, 1762.5821, 1755.429572, 1755.800992, 1763.248765, 1757.119566, 1766.708679, 1762.19164]
        x_velocities: [0.7601731415, 0.7531147321, 0.7726287421, 0.7635932094, 0.7564426124, 0.7568046736, 0.7642695427, 0.7581330463, 0.767728798, 0.7632053406]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1757.231614
        return_std: 5.9348666
        mean_x_velocity: 0.7582379918
        mean_length: 1000
        returns: [1756.788135, 1759.742518, 1750.171053, 1763.240582, 1758.115455, 1755.598573, 1760.579693, 1762.502617, 1743.358836, 1762.218681]
        x_velocities: [0.7577900971, 0.7607502135, 0.7511823127, 0.7642440816, 0.7591177809, 0.7566115275, 0.7615871678, 0.763508997, 0.7443673347, 0.7632204055]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1756.465917
        return_std: 8.178834456
        mean_x_velocity: 0.7574843211
        mean_length: 1000
        returns: [1746.547489, 1759.310681, 1761.448617, 1752.591704, 1748.173965, 1757.347502, 1760.042133, 1746.206905, 1758.313097, 1774.677074]
        x_velocities: [0.747548186, 0.7603268664, 0.7624934779, 0.7535961606, 0.7491945572, 0.7583768375, 0.7610571598, 0.7472166098, 0.7593372307, 0.7756961251]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_reference: expert_policy
expert_return: 1758.097542
return_ratio: 0.0153128554
learned_return_gap: 8695.775404
correlation:
  pearson: 0.9998338105
  pearson_without_learner: -0.3094791105
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    learner_rollouts: 100
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 1752.816315, 9111.572238, 1000]
    - [expert_policy_rollouts, 1750.076799, 9314.099995, 1000]
    - [expert_policy_rollouts, 1764.89748, 9033.548989, 1000]
    - [expert_policy_rollouts, 1745.276377, 9105.415513, 1000]
    - [expert_policy_rollouts, 1752.761235, 9098.853833, 1000]
    - [expert_policy_rollouts, 1760.276603, 8986.704145, 1000]
    - [expert_policy_rollouts, 1751.775248, 9228.335807, 1000]
    - [expert_policy_rollouts, 1746.775727, 9358.888006, 1000]
    - [expert_policy_rollouts, 1766.480723, 9185.457229, 1000]
    - [expert_policy_rollouts, 1754.371669, 9139.762966, 1000]
    - [expert_policy_rollouts, 1769.249652, 9115.735063, 1000]
    - [expert_policy_rollouts, 1767.383521, 9089.353685, 1000]
    - [expert_policy_rollouts, 1746.543446, 9116.034692, 1000]
    - [expert_policy_rollouts, 1746.375353, 9201.652988, 1000]
    - [expert_policy_rollouts, 1759.81976, 9140.77049, 1000]
    - [expert_policy_rollouts, 1760.360598, 9123.742036, 1000]
    - [expert_policy_rollouts, 1750.126444, 9112.778107, 1000]
    - [expert_policy_rollouts, 1767.811703, 9159.84565, 1000]
    - [expert_policy_rollouts, 1766.053902, 9147.678578, 1000]
    - [expert_policy_rollouts, 1753.054912, 9116.696504, 1000]
    - [expert_policy_rollouts, 1757.135829, 9247.032059, 1000]
    - [expert_policy_rollouts, 1756.205215, 9037.270013, 1000]
    - [expert_policy_rollouts, 1754.032284, 9164.317723, 1000]
    - [expert_policy_rollouts, 1749.663339, 9288.668163, 1000]
    - [expert_policy_rollouts, 1761.578577, 9136.031033, 1000]
    - [expert_policy_rollouts, 1756.057763, 9278.688224, 1000]
    - [expert_policy_rollouts, 1752.450422, 9216.069559, 1000]
    - [expert_policy_rollouts, 1756.264348, 9192.816997, 1000]
    - [expert_policy_rollouts, 1766.415721, 9118.56523, 1000]
    - [expert_policy_rollouts, 1750.809326, 9007.870051, 1000]
    - [expert_policy_rollouts, 1761.285125, 9079.60633, 1000]
    - [expert_policy_rollouts, 1749.912195, 9175.5346, 1000]
    - [expert_policy_rollouts, 1752.634289, 9038.285037, 1000]
    - [expert_policy_rollouts, 1769.580766, 9014.55237, 1000]
    - [expert_policy_rollouts, 1751.585538, 9175.170256, 1000]
    - [expert_policy_rollouts, 1762.333831, 8963.901646, 1000]
    - [expert_policy_rollouts, 1755.120213, 9183.18163, 1000]
    - [expert_policy_rollouts, 1748.517239, 9240.357503, 1000]
    - [expert_policy_rollouts, 1759.502965, 9200.645625, 1000]
    - [expert_policy_rollouts, 1748.830537, 9150.876005, 1000]
    - [expert_policy_rollouts, 1764.012643, 9130.072472, 1000]
    - [expert_policy_rollouts, 1759.26406, 9103.352642, 1000]
    - [expert_policy_rollouts, 1751.234569, 9041.486443, 1000]
    - [expert_policy_rollouts, 1756.097874, 9423.942827, 1000]
    - [expert_policy_rollouts, 1760.907712, 9167.23112, 1000]
    - [expert_policy_rollouts, 1753.685018, 9150.263623, 1000]
    - [expert_policy_rollouts, 1753.020772, 9035.208265, 1000]
    - [expert_policy_rollouts, 1758.875794, 9140.674813, 1000]
    - [expert_policy_rollouts, 1761.161512, 8936.027123, 1000]
    - [expert_policy_rollouts, 1763.098915, 9140.287574, 1000]
    - [learner_rollouts, 27.95473281, 415.436249, 31]
    - [learner_rollouts, 33.07395477, 497.522805, 37]
    - [learner_rollouts, 26.14824971, 387.6843615, 29]
    - [learner_rollouts, 26.14529606, 387.6846147, 29]
    - [learner_rollouts, 23.49908293, 346.5623321, 26]
    - [learner_rollouts, 34.89765072, 525.4159665, 39]
    - [learner_rollouts, 27.13176442, 401.7612032, 30]
    - [learner_rollouts, 21.7082664, 318.2393759, 24]
    - [learner_rollouts, 22.57959185, 331.8518421, 25]
    - [learner_rollouts, 21.68378816, 318.1470115, 24]
    - [learner_rollouts, 27.93474621, 415.4783269, 31]
    - [learner_rollouts, 35.83069344, 538.9010221, 40]
    - [learner_rollouts, 24.2805788, 360.2965272, 27]
    - [learner_rollouts, 28.80484117, 429.4395672, 32]
    - [learner_rollouts, 28.79711283, 428.5559992, 32]
    - [learner_rollouts, 25.28557464, 373.6281854, 28]
    - [learner_rollouts, 35.75577838, 538.2834902, 40]
    - [learner_rollouts, 27.95587815, 415.6099342, 31]
    - [learner_rollouts, 27.03601272, 401.1537604, 30]
    - [learner_rollouts, 25.20111328, 375.0446544, 28]
    - [learner_rollouts, 33.10628028, 498.4772842, 37]
    - [learner_rollouts, 28.84754047, 429.5355216, 32]
    - [learner_rollouts, 26.15539763, 388.0787005, 29]
    - [learner_rollouts, 34.94132924, 525.3881458, 39]
    - [learner_rollouts, 23.38746133, 345.9981614, 26]
    - [learner_rollouts, 26.16980648, 387.4626159, 29]
    - [learner_rollouts, 23.41648401, 346.8661488, 26]
    - [learner_rollouts, 23.48683496, 346.3371972, 26]
    - [learner_rollouts, 38.47478036, 577.8829949, 43]
    - [learner_rollouts, 14.39810025, 203.3157468, 16]
    - [learner_rollouts, 27.91658281, 415.0144401, 31]
    - [learner_rollouts, 27.0355975, 401.8398842, 30]
    - [learner_rollouts, 30.61457873, 456.2373271, 34]
    - [learner_rollouts, 28.73369551, 428.966711, 32]
    - [learner_rollouts, 28.80569198, 428.9539153, 32]
    - [learner_rollouts, 34.87904479, 525.2974672, 39]
    - [learner_rollouts, 28.799252, 428.6193615, 32]
    - [learner_rollouts, 26.14319802, 387.3945226, 29]
    - [learner_rollouts, 27.0365264, 401.1206318, 30]
    - [learner_rollouts, 28.82021434, 429.5785838, 32]
    - [learner_rollouts, 34.9792681, 524.6728682, 39]
    - [learner_rollouts, 28.81542405, 428.9702838, 32]
    - [learner_rollouts, 28.84959102, 429.5563041, 32]
    - [learner_rollouts, 26.14558356, 387.8695531, 29]
    - [learner_rollouts, 27.04195759, 401.9083437, 30]
    - [learner_rollouts, 24.26260081, 360.7027599, 27]
    - [learner_rollouts, 33.09851492, 497.4665342, 37]
    - [learner_rollouts, 23.60617038, 346.0596064, 26]
    - [learner_rollouts, 27.92394676, 414.8626507, 31]
    - [learner_rollouts, 34.87030891, 524.0627459, 39]
    - [learner_rollouts, 33.98854132, 511.3884171, 38]
    - [learner_rollouts, 24.36431718, 359.6871174, 27]
    - [learner_rollouts, 27.94963342, 414.8541433, 31]
    - [learner_rollouts, 27.02711298, 401.5053908, 30]
    - [learner_rollouts, 27.93284448, 414.8741546, 31]
    - [learner_rollouts, 26.93580746, 401.6937691, 30]
    - [learner_rollouts, 36.72309998, 550.8285156, 41]
    - [learner_rollouts, 35.84659316, 537.3774276, 40]
    - [learner_rollouts, 28.82366699, 429.2524297, 32]
    - [learner_rollouts, 23.47879856, 345.4658835, 26]
    - [learner_rollouts, 25.26570532, 374.0423218, 28]
    - [learner_rollouts, 37.56320176, 564.0399942, 42]
    - [learner_rollouts, 23.48819708, 346.5124652, 26]
    - [learner_rollouts, 26.97110773, 401.6608581, 30]
    - [learner_rollouts, 26.16311968, 387.8119647, 29]
    - [learner_rollouts, 23.48560218, 347.1438743, 26]
    - [learner_rollouts, 26.079618, 386.9575341, 29]
    - [learner_rollouts, 34.87718383, 524.939509, 39]
    - [learner_rollouts, 17.98885881, 261.4215083, 20]
    - [learner_rollouts, 26.10675291, 387.8732096, 29]
    - [learner_rollouts, 28.84792301, 429.320422, 32]
    - [learner_rollouts, 24.44380272, 359.7833734, 27]
    - [learner_rollouts, 38.49439079, 578.1107187, 43]
    - [learner_rollouts, 27.02906057, 400.6548299, 30]
    - [learner_rollouts, 23.5069923, 345.5007801, 26]
    - [learner_rollouts, 26.12616411, 387.6188456, 29]
    - [learner_rollouts, 35.7773084, 537.59235, 40]
    - [learner_rollouts, 27.0358677, 401.4814793, 30]
    - [learner_rollouts, 17.98990364, 261.4944374, 20]
    - [learner_rollouts, 27.953968, 415.7405751, 31]
    - [learner_rollouts, 22.62783109, 332.3006459, 25]
    - [learner_rollouts, 22.59298561, 331.474482, 25]
    - [learner_rollouts, 25.25353149, 373.5926278, 28]
    - [learner_rollouts, 24.36781274, 360.2742358, 27]
    - [learner_rollouts, 26.05869391, 388.0592936, 29]
    - [learner_rollouts, 24.35234407, 359.4317314, 27]
    - [learner_rollouts, 22.4839615, 331.9647918, 25]
    - [learner_rollouts, 28.02784693, 415.8007154, 31]
    - [learner_rollouts, 27.8947018, 415.0010628, 31]
    - [learner_rollouts, 27.9164765, 415.8679269, 31]
    - [learner_rollouts, 24.41285625, 360.937974, 27]
    - [learner_rollouts, 27.92097493, 415.1271281, 31]
    - [learner_rollouts, 26.05580848, 387.8682685, 29]
    - [learner_rollouts, 38.51837952, 577.8594401, 43]
    - [learner_rollouts, 25.385631, 374.1122793, 28]
    - [learner_rollouts, 27.9550926, 415.7634396, 31]
    - [learner_rollouts, 26.15861847, 388.0814501, 29]
    - [learner_rollouts, 34.06365619, 510.5880314, 38]
    - [learner_rollouts, 31.2775009, 470.3860397, 35]
    - [learner_rollouts, 33.10081643, 498.0007057, 37]
wasserstein:
  w1: 0.991453118
  w2: 1.009071726
  states_per_set: 897
  expert_states_available: 49811
  learner_states_available: 897
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: its episodes last 30 steps, the demos' 996 (below 0.80 of them); largest gap rootx_vel 6.92 spreads (limit 2.00); next rooty 2.71, rootz 1.27; demos against demos 0.02"
  largest_gap: 6.915263093
  largest_gap_state: rootx_vel
  mean_gap: 1.493845924
  demos_against_demos_gap: 0.0152632956
  gap_limit: 2
  episode_length: 29.9
  demo_episode_length: 996.22
  length_ratio: 0.03001345084
  min_length_ratio: 0.8
  episodes: 30
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootx_vel, 6.915263093, -0.09757362554, 0.7577796934, 0.1236906402]
    - [rooty, 2.712257306, -0.4179378901, -0.1540463017, 0.09729592684]
    - [rootz, 1.271973717, -0.02031485217, 0.04071732977, 0.04822835382]
    - [rooty_vel, 0.8113665065, -0.6918304951, -0.01013803972, 1.596425632]
    - [ankle, 0.7791084911, 0.007867161266, -0.1114833611, 0.4862004068]
    - [rootz_vel, 0.7191444578, -0.03670878832, 0.001470852286, 0.567437183]
    - [knee_vel, 0.7131636048, -0.0776781972, -0.002956398677, 0.4003628846]
    - [knee, 0.7063265327, -0.1094142908, -0.1066427621, 0.01275861695]
    - [ankle_vel, 0.6616542792, 0.1089290893, -0.01334684719, 6.474263503]
    - [hip_vel, 0.6076377076, 0.6706900916, 0.01499698409, 2.691051073]
    - [hip, 0.5344094692, 0.4836453777, 0.3849994376, 0.1846014865]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
expert_policy_verdict:
  verdict: does
  summary: does what the demos do (largest gap knee 0.06 spreads, limit 2.00; demos against demos 0.02; episodes 1000 steps, the demos' 996)
  largest_gap: 0.06006144646
  largest_gap_state: knee
  mean_gap: 0.01883999157
  demos_against_demos_gap: 0.0152632956
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 996.22
  length_ratio: 1.003794343
  min_length_ratio: 0.8
  episodes: 30
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [knee, 0.06006144646, -0.1059516691, -0.1066427621, 0.01275861695]
    - [rooty_vel, 0.04034141607, -0.002396789517, -0.01013803972, 1.596425632]
    - [knee_vel, 0.03604505223, -0.003036077644, -0.002956398677, 0.4003628846]
    - [rootz_vel, 0.02273419799, 0.003228016586, 0.001470852286, 0.567437183]
    - [rootx_vel, 0.01857972296, 0.7588418011, 0.7577796934, 0.1236906402]
    - [hip_vel, 0.006563677415, 0.0133082721, 0.01499698409, 2.691051073]
    - [ankle, 0.005665320178, -0.1090541171, -0.1114833611, 0.4862004068]
    - [rooty, 0.004990764266, -0.1537815142, -0.1540463017, 0.09729592684]
    - [hip, 0.004811555877, 0.3854008925, 0.3849994376, 0.1846014865]
    - [ankle_vel, 0.003973837571, -0.01464188402, -0.01334684719, 6.474263503]
    - [rootz, 0.003472916205, 0.04059979099, 0.04071732977, 0.04822835382]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
wall_s: 3.928278515
evaluated_run:
  directory: runs/pogo_s5000
  state: done
  completed_iterations: 75
