description: "standard budget (400k env steps) for the adversarial baselines: adversarial settings at the code's defaults"
base: /work/main/config/profiles/standard.yaml
adversarial: {updates: 50}
