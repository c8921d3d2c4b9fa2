description: "AIRL trial: both changes, the logit f(s, s') alone and Gymnasium's termination off during learning"
base: standard
adversarial: {updates: 50, airl_log_pi: false}
tasks:
  hopper: {sac: {terminate_when_unhealthy: false}}
  walker2d: {sac: {terminate_when_unhealthy: false}}
  ant: {sac: {terminate_when_unhealthy: false}}
