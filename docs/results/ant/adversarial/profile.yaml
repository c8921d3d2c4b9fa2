description: "standard budget (400k env steps) for the adversarial baselines: adversarial settings at the code's defaults"
base: standard
adversarial: {updates: 50}
