description: "standard (400k env steps), IRL seed 1, feature induction every 5 iterations from iteration 10 (gap: trajectory), sac.action_penalty 0.5"
base: standard
irl: {seed: 1}
induction: {every: 5, start: 10, gap: trajectory}
sac: {action_penalty: 0.5, threads: 1}
# Pinned on 2026-12-24 (ant block): config/tasks/ant.yaml, which a profile's top-level keys do not
# override, has since changed; this block keeps the settings the runs here used (settings.yaml).
tasks:
  ant: {sac: {action_penalty: 0.5}}
