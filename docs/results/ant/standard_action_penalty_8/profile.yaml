description: "standard (400k env steps), IRL seed 0, no feature induction, sac.action_penalty 8"
base: standard
sac: {action_penalty: 8.0, threads: 1}
# Pinned on 2026-12-24 (ant block): config/tasks/ant.yaml, which a profile's top-level keys do not
# override, has since changed; this block keeps the settings the runs here used (settings.yaml).
tasks:
  ant: {induction: {every: 0, gap: expert_std}}
