description: "AIRL trial: the discriminator logit f(s, s') alone, without the policy's log pi"
base: standard
adversarial: {updates: 50, airl_log_pi: false}
