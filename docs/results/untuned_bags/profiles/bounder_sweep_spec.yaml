# The sweep that ran bounder_s5000_induction_seed1 and _seed2: IRL seeds 1 and 2 of the
# description package's task file on the bags of `scripts/untuned_bags OUT` (OUT/bags/; set the
# two bag paths to yours). Paths are relative to this file.
#   treward sweep --spec bounder_sweep_spec.yaml --machines machines.yaml --out runs/bounder_sweep
# (the machines file of the run: one machine, localhost, slots: 1; the study's other run took
# the second core)
name: bounder_seeds
tasks: [../../../../examples/robots/bounder_description/config/bounder.yaml]
modes: [proposed]
seeds: [1, 2]
profile: bounder_sweep_profile.yaml
protocols: [gymnasium]
bags: {bounder: OUT/bags/bounder_s5000.bag}
non_expert_bags: {bounder: OUT/bags/bounder_non_expert.bag}
