# Ant-v4 task file for treward: what differs from the defaults of config/task_template.yaml
# (the template lists every key, its default and its range).

robot:                       # the robot (Gymnasium Ant-v4; docs/tasks.md)
  model: ant.xml
  frame_skip: 5              # 20 Hz
  # observation: the default, every joint with the free joint's x and y left out
  health:                    # Gymnasium: every qpos / qvel entry finite and 0.2 <= z <= 1
    finite: true
    bounds:
      - {entries: [torso_z], low: 0.2, high: 1.0, closed: true}
  reset: {noise: 0.1, velocity_noise: normal}
  ground_truth: {forward: {body: torso}, ctrl_cost_weight: 0.5, healthy_reward: 1.0}

# 27 observation dimensions -> 4059 candidate monomials of degree 1..3
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]

selection:
  manual: [torso_vx, torso_z, torso_z^2, torso_qw, torso_vy^2]
                             # monomials by state name; used only by mode: manual
                             # (treward select/learn --mode manual). Ground truth: torso_vx
                             # + 1 while healthy (0.2 <= torso_z <= 1) - 0.5 |a|^2; this list:
                             # forward velocity, a height band, uprightness (qw), sideways-drift
                             # penalty
  num_features: 20           # k (the paper's value)
  ranking:
    expectation: mean        # rank candidates on per-state means, so a candidate does not score
                             # by how long its demonstrations last (19 of the shipped expert's
                             # 150 demos end early; docs/selection.md, "Ranking on per-state means")

# The SAC schedule that lets SAC learn Ant within 400k env steps (docs/RESULTS.md, "Ground-truth
# reference"): SAC on Ant's own reward gives 948 with the recipe's 0.5 updates per env step and
# expert-state resets 0.5, 2241 with one update per env step and no resets. It overrides the
# profile's values (a profile's tasks.ant block overrides it in turn).
sac:
  terminate_when_unhealthy: true  # Gymnasium's termination on during IRL (authors' code: off):
                                  # a flipped ant cannot right itself
  updates_per_transition: 1       # one SAC update per env step (recipe: 0.5)
  action_penalty: 8               # SAC trains on R(s') - 8 |a|^2: a prior on the learner, not a
                                  # term of the reward (reward.yaml and /reward do not hold it).
                                  # A state-only reward cannot see torque, and without it the
                                  # learner flails; IRL seed 0 with induction (the trajectory gap
                                  # then): -741, 59, 253, 983, 1423, 959 for 0, 0.5, 2, 4, 8, 16;
                                  # over IRL seeds 0-2 at 8: 1350 +- 262 (docs/RESULTS.md, "Feature
                                  # induction and the per-task SAC schedule"); picked by the
                                  # ground-truth return, so not yet a ground-truth-free key (docs/
                                  # RESULTS.md, "Terms that do not depend on luck"). IRL modes
                                  # only: the ground-truth reference trains on Ant's own reward,
                                  # which has its control cost
irl:
  expert_reset_prob: 0            # SAC episodes start from the task's own reset (recipe: 0.5)
