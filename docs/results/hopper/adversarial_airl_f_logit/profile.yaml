description: "AIRL trial: the discriminator logit f(s, s') alone, without the policy's log pi"
base: /work/main/config/profiles/standard.yaml
adversarial: {updates: 50, airl_log_pi: false}
