description: "adversarial trial: the standard budget with Gymnasium's termination off during learning (the authors' code's setting), for AIRL's signed reward"
base: standard
adversarial: {updates: 50}
tasks:
  hopper: {sac: {terminate_when_unhealthy: false}}
  walker2d: {sac: {terminate_when_unhealthy: false}}
  ant: {sac: {terminate_when_unhealthy: false}}
