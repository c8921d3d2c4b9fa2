description: "AIRL trial: both changes, the logit f(s, s') alone and Gymnasium's termination off during learning"
base: standard
adversarial: {updates: 50, airl_log_pi: false}
tasks:
  hopper: {sac: {terminate_when_unhealthy: false}}
  walker2d: {sac: {terminate_when_unhealthy: false}}
  ant: {irl: {expert_reset_prob: 0.5}, sac: {action_penalty: 0, terminate_when_unhealthy: false, updates_per_transition: 0.5}}
# Pinned on 2026-12-24 (ant block): config/tasks/ant.yaml, which a profile's top-level keys do not
# override, has since changed; this block keeps the settings the runs here used (settings.yaml).
