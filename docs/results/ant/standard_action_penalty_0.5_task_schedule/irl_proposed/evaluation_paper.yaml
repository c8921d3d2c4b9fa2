# treward evaluate --reward runs/ant_ap05_task_schedule/reward.yaml --policy runs/ant_ap05_task_schedule/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -6.563*ankle_3_vel + 0.6566*ankle_4_vel - 291.5*ankle_3_vel^2 + 53.69*ankle_3_vel*ankle_4_vel - 28.22*ankle_3_vel^2*ankle_4_vel - 14.3*ankle_1 + 0.009523*torso_vz - 0.8877*torso_wx - 2.223*ankle_1*torso_vz - 21.87*ankle_1*torso_wx + 62.2*torso_vz*torso_wx + 57.56*ankle_1*torso_vz*torso_wx + 87.96*torso_z - 0.2318*torso_z*torso_vz - 2.728*torso_z*torso_wx + 97.4*torso_z*torso_vz*torso_wx - 4.32*hip_2 + 155.3*torso_vx - 11.94*hip_2*torso_vx - 12.46*torso_z*ankle_4_vel
reward_parameters: 20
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
  policy_file: runs/ant_ap05_task_schedule/policy.bin
  pooled:
    episodes: 5
    return_mean: -19.24331221
    return_std: 173.0166672
    mean_x_velocity: 0.7860568256
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: -19.24331221
        return_std: 173.0166672
        mean_x_velocity: 0.7860568256
        mean_length: 1000
        returns: [-299.5165315, 152.8844049, 172.6206976, -85.35761285, -36.84751916]
        x_velocities: [0.2639584386, 1.141518587, 1.13696847, 0.6095156066, 0.7783230265]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/ant_expert.bin
  pooled:
    episodes: 5
    return_mean: 4362.108686
    return_std: 152.3521516
    mean_x_velocity: 4.484587773
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 4362.108686
        return_std: 152.3521516
        mean_x_velocity: 4.484587773
        mean_length: 1000
        returns: [4469.453649, 4083.194095, 4364.708893, 4367.670946, 4525.515848]
        x_velocities: [4.587168485, 4.203450928, 4.475345429, 4.496114976, 4.660859047]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 4082.627527
  return_std: 942.6007656
expert_reference: expert_demos
expert_return: 4082.627527
return_ratio: -0.004713462613
learned_return_gap: 40553.27213
correlation:
  pearson: 0.8856728582
  pearson_without_learner: 0.9959391533
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 91646.55008, 1000]
    - [expert_policy_rollouts, 4069.085201, 84604.41757, 1000]
    - [expert_policy_rollouts, 4466.268593, 88575.20343, 1000]
    - [expert_policy_rollouts, 4616.9704, 92189.94715, 1000]
    - [expert_policy_rollouts, 4462.268195, 88626.17966, 1000]
    - [expert_policy_rollouts, 4257.440553, 86640.48751, 1000]
    - [expert_policy_rollouts, 4619.037987, 91175.48557, 1000]
    - [expert_policy_rollouts, 4612.49619, 91206.67214, 1000]
    - [expert_policy_rollouts, 4530.145487, 90155.73588, 1000]
    - [expert_policy_rollouts, 4289.379547, 86877.44223, 1000]
    - [expert_policy_rollouts, 4484.455314, 89504.11794, 1000]
    - [expert_policy_rollouts, 4718.360772, 92516.58486, 1000]
    - [expert_policy_rollouts, 1652.869029, 33653.28734, 1000]
    - [expert_policy_rollouts, 4364.07619, 87943.33841, 1000]
    - [expert_policy_rollouts, 4312.233515, 87987.54246, 1000]
    - [expert_policy_rollouts, 4344.440161, 88159.70519, 1000]
    - [expert_policy_rollouts, 4411.372583, 88757.52831, 1000]
    - [expert_policy_rollouts, 4643.455105, 91587.64456, 1000]
    - [expert_policy_rollouts, 4459.851667, 89551.48169, 1000]
    - [expert_policy_rollouts, 4601.949527, 90167.21287, 1000]
    - [expert_policy_rollouts, 4441.343103, 87818.94058, 1000]
    - [expert_policy_rollouts, 1277.101644, 23788.91889, 1000]
    - [expert_policy_rollouts, 4156.022265, 85579.07454, 1000]
    - [expert_policy_rollouts, 3389.34695, 66143.08825, 1000]
    - [expert_policy_rollouts, 4432.937146, 88926.9571, 1000]
    - [expert_policy_rollouts, 4652.391334, 91159.54031, 1000]
    - [expert_policy_rollouts, 1010.821529, 19105.48593, 1000]
    - [expert_policy_rollouts, 4433.250959, 88675.87765, 1000]
    - [expert_policy_rollouts, 4094.084297, 84679.47933, 1000]
    - [expert_policy_rollouts, 444.3483421, 27892.50642, 1000]
    - [expert_policy_rollouts, 4540.199873, 90280.23746, 1000]
    - [expert_policy_rollouts, 4416.78171, 88131.62158, 1000]
    - [expert_policy_rollouts, 4461.865316, 89406.85491, 1000]
    - [expert_policy_rollouts, 4540.590248, 89947.4577, 1000]
    - [expert_policy_rollouts, 4449.174856, 89555.61888, 1000]
    - [expert_policy_rollouts, 4448.870466, 89057.81312, 1000]
    - [expert_policy_rollouts, 4274.71491, 86809.80803, 1000]
    - [expert_policy_rollouts, 4430.16955, 88979.72283, 1000]
    - [expert_policy_rollouts, 4200.811188, 85760.66492, 1000]
    - [expert_policy_rollouts, 4451.323994, 89398.43452, 1000]
    - [expert_policy_rollouts, 4276.818287, 87319.15613, 1000]
    - [expert_policy_rollouts, 4401.359936, 88096.61324, 1000]
    - [expert_policy_rollouts, 4199.009764, 85669.38142, 1000]
    - [expert_policy_rollouts, 4623.23815, 91127.87012, 1000]
    - [expert_policy_rollouts, 4536.825867, 89949.70364, 1000]
    - [expert_policy_rollouts, 4462.352222, 88991.43885, 1000]
    - [expert_policy_rollouts, 4524.842645, 89417.16548, 1000]
    - [expert_policy_rollouts, 4264.799302, 86094.94247, 1000]
    - [expert_policy_rollouts, 2949.879662, 57903.78646, 1000]
    - [expert_policy_rollouts, 4414.216822, 88569.37356, 1000]
    - [non_expert_demos, 560.291428, 24548.78768, 1000]
    - [non_expert_demos, 851.0480317, 24587.1404, 1000]
    - [non_expert_demos, 295.8808268, 24735.85434, 1000]
    - [non_expert_demos, 841.5335258, 24520.64528, 1000]
    - [non_expert_demos, 851.8970256, 24685.11303, 1000]
    - [non_expert_demos, 852.7809493, 24638.29208, 1000]
    - [non_expert_demos, 451.744037, 24749.79569, 1000]
    - [non_expert_demos, 824.6002671, 24903.35384, 1000]
    - [non_expert_demos, 842.6573053, 24748.85617, 1000]
    - [non_expert_demos, 825.3701471, 24557.84743, 1000]
    - [non_expert_demos, 839.8825528, 24697.05798, 1000]
    - [non_expert_demos, 813.6113791, 24453.99173, 1000]
    - [non_expert_demos, 829.7060302, 24506.6194, 1000]
    - [non_expert_demos, 846.6551972, 24545.29336, 1000]
    - [non_expert_demos, 817.6618984, 24774.74147, 1000]
    - [non_expert_demos, 845.9031692, 24765.82509, 1000]
    - [non_expert_demos, 845.2692949, 24447.69699, 1000]
    - [non_expert_demos, 821.2874739, 24540.12973, 1000]
    - [non_expert_demos, 829.1927565, 24513.93921, 1000]
    - [non_expert_demos, 845.245289, 24544.43338, 1000]
    - [learner_rollouts, -142.2575685, 46603.03157, 1000]
    - [learner_rollouts, 163.7197547, 52117.79113, 1000]
    - [learner_rollouts, 117.8672955, 51227.51035, 1000]
    - [learner_rollouts, 186.138796, 51871.78333, 1000]
    - [learner_rollouts, -381.5603844, 23206.65985, 1000]
    - [learner_rollouts, 261.586165, 53391.31472, 1000]
    - [learner_rollouts, 191.6202205, 51390.4319, 1000]
    - [learner_rollouts, 152.313732, 52507.80624, 1000]
    - [learner_rollouts, 186.4726845, 51161.00553, 1000]
    - [learner_rollouts, 76.69800167, 49666.5118, 1000]
    - [learner_rollouts, -320.8667824, 20276.65205, 1000]
    - [learner_rollouts, 252.4878422, 52594.24235, 1000]
    - [learner_rollouts, 108.4168296, 50154.98508, 1000]
    - [learner_rollouts, 143.5502944, 52174.72651, 1000]
    - [learner_rollouts, 105.8485809, 49495.79532, 1000]
    - [learner_rollouts, -297.4297857, 22382.01225, 1000]
    - [learner_rollouts, 243.1191172, 52296.37462, 1000]
    - [learner_rollouts, -227.63343, 43004.80633, 1000]
    - [learner_rollouts, -13.51518562, 49608.15824, 1000]
    - [learner_rollouts, -353.992489, 23365.23268, 1000]
    - [learner_rollouts, -348.2901145, 20749.60431, 1000]
    - [learner_rollouts, 221.3091412, 52726.34336, 1000]
    - [learner_rollouts, -142.1593113, 26565.58747, 1000]
    - [learner_rollouts, -440.1289011, 14631.83683, 1000]
    - [learner_rollouts, 184.8901276, 52338.75378, 1000]
    - [learner_rollouts, -217.1332083, 24957.4985, 1000]
    - [learner_rollouts, -616.7396811, 28380.4348, 1000]
    - [learner_rollouts, 63.77910038, 45660.93284, 1000]
    - [learner_rollouts, 161.8695953, 51859.6449, 1000]
    - [learner_rollouts, 80.66657151, 49045.32474, 1000]
    - [learner_rollouts, -295.7980784, 38238.07211, 1000]
    - [learner_rollouts, 119.6043412, 51867.13484, 1000]
    - [learner_rollouts, -471.9750337, 36478.12645, 1000]
    - [learner_rollouts, 149.6462405, 52307.1342, 1000]
    - [learner_rollouts, 199.2698449, 51366.7003, 1000]
    - [learner_rollouts, -419.4400687, 28870.67627, 1000]
    - [learner_rollouts, 141.0283683, 51358.67935, 1000]
    - [learner_rollouts, -203.5252295, 25298.63575, 1000]
    - [learner_rollouts, 117.8622143, 50963.89918, 1000]
    - [learner_rollouts, -549.9435918, 15963.43781, 1000]
    - [learner_rollouts, 117.4472474, 50935.89312, 1000]
    - [learner_rollouts, 151.9881717, 51280.36823, 1000]
    - [learner_rollouts, -480.8099625, 26450.21946, 1000]
    - [learner_rollouts, -688.3732013, 22071.00158, 1000]
    - [learner_rollouts, -313.4738975, 22674.35046, 1000]
    - [learner_rollouts, -202.0755973, 27393.39945, 1000]
    - [learner_rollouts, 141.7747014, 51648.19062, 1000]
    - [learner_rollouts, 205.8762837, 51744.27455, 1000]
    - [learner_rollouts, -784.5986218, 23212.01353, 1000]
    - [learner_rollouts, 125.884233, 51350.77058, 1000]
    - [learner_rollouts, -379.0674643, 20476.10589, 1000]
    - [learner_rollouts, -231.671817, 23802.06453, 1000]
    - [learner_rollouts, -210.7315128, 32022.18379, 1000]
    - [learner_rollouts, -395.2106086, 28584.02186, 1000]
    - [learner_rollouts, 147.0714999, 51105.13007, 1000]
    - [learner_rollouts, 171.9484761, 51544.76672, 1000]
    - [learner_rollouts, 60.153019, 50599.94795, 1000]
    - [learner_rollouts, -478.7560546, 19852.81207, 1000]
    - [learner_rollouts, 150.9547029, 51096.17443, 1000]
    - [learner_rollouts, 169.8986739, 51177.0509, 1000]
    - [learner_rollouts, -464.8642414, 32748.92735, 1000]
    - [learner_rollouts, -2.152315283, 44184.60718, 1000]
    - [learner_rollouts, 191.2622284, 53106.92965, 1000]
    - [learner_rollouts, -1137.032106, 33314.42314, 1000]
    - [learner_rollouts, 65.38946092, 49047.42459, 1000]
    - [learner_rollouts, 213.7054573, 52311.26629, 1000]
    - [learner_rollouts, 84.97481049, 50115.95758, 1000]
    - [learner_rollouts, 87.44022049, 50870.56176, 1000]
    - [learner_rollouts, 171.1808472, 51846.25029, 1000]
    - [learner_rollouts, 139.5020493, 51475.277, 1000]
    - [learner_rollouts, 105.1077845, 51537.69064, 1000]
    - [learner_rollouts, -308.4170177, 32151.11123, 1000]
    - [learner_rollouts, 114.7084628, 50585.60575, 1000]
    - [learner_rollouts, -739.3234595, 16216.61005, 1000]
    - [learner_rollouts, 90.54700689, 49233.78228, 1000]
    - [learner_rollouts, -630.5299396, 19886.18882, 1000]
    - [learner_rollouts, -432.5206095, 19043.26479, 1000]
    - [learner_rollouts, 112.7531347, 51441.9357, 1000]
    - [learner_rollouts, -531.5585292, 42763.25523, 1000]
    - [learner_rollouts, -96.64560607, 30374.14377, 1000]
wasserstein:
  w1: 1.626303704
  w2: 1.643200605
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 35.20888347
